// fast == pcl, cluster for cluster, on the real KITTI HDL-64E frames 000000..000005 (float32
// x y z r; ground removed at z > -1.5 m, the sensor being 1.73 m up). The data lives outside
// the repository (PNLIDAR_SHARED_DATA_DIR); the test skips when it is absent.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "equivalence.h"

namespace pnlidar::clustering::test {
namespace {

namespace fs = std::filesystem;

std::vector<Xyz> read_kitti(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<float> raw;
  float v[4];
  while (in.read(reinterpret_cast<char*>(v), sizeof v)) raw.insert(raw.end(), v, v + 4);
  std::vector<Xyz> pts;
  for (std::size_t i = 0; i + 3 < raw.size(); i += 4)
    if (std::isfinite(raw[i]) && std::isfinite(raw[i + 1]) && std::isfinite(raw[i + 2]))
      pts.push_back({raw[i], raw[i + 1], raw[i + 2]});
  return pts;
}

TEST(RealScans, KittiHdl64e) {
  const fs::path dir = fs::path(PNLIDAR_SHARED_DATA_DIR) / "kitti_object/training/velodyne";
  if (!fs::exists(dir / "000000.bin")) GTEST_SKIP() << "KITTI frames not found in " << dir << " (shared data not present)";
  AdaptiveConfig hdl;
  hdl.rings = RingLayout(0.4, 0.1, 80.0);
  AdaptiveConfig hdl_merge = hdl;
  hdl_merge.merge_ring_borders = true;
  AdaptiveConfig vlp_params;  // the authors' VLP-16 settings on a 64-beam scan
  const std::vector<Variant> adaptive{{"adaptive 2deg", true, vlp_params},
                                      {"adaptive 0.4deg", true, hdl},
                                      {"adaptive 0.4deg+merge", true, hdl_merge}};
  // Euclidean at 0.3 m on odd frames and 0.2 m on even ones (PCL takes up to a second a scan).
  auto variants_for = [&](int k) {
    auto v = adaptive;
    v.push_back(k % 2 ? Variant{"euclidean 0.3", false, {}, 0.3, {5, 30000}}
                      : Variant{"euclidean 0.2 min1", false, {}, 0.2, {1, 1u << 30}});
    return v;
  };
  for (int k = 0; k <= 5; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.bin", k);
    const auto pts = read_kitti(dir / name);
    ASSERT_GT(pts.size(), 100000u) << name;
    // The sensor is 1.73 m above the road: a z threshold as the authors' ground removal.
    const auto kept = above(pts, -1.5f);
    compare(std::string("kitti ") + name, view(kept), variants_for(k));
  }
}

const auto* const summary = ::testing::AddGlobalTestEnvironment(new Summary);

}  // namespace
}  // namespace pnlidar::clustering::test
