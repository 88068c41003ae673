// KITTI velodyne scans (float32 x y z reflectance), and the rings sources.kitti recovers
// from their order.

#include <cmath>

#include "fuzz_support.h"
#include "pnlidar/io/kitti_velodyne.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pnlidar;
  static fuzz::InputFile file("input.bin");
  const auto& path = file.write(data, size);
  try {
    const kitti::VeloScan scan = kitti::read_velodyne_bin(path);
    for (const kitti::VeloPoint& p : scan.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fuzz::fail("a non-finite point was kept");
    std::vector<std::uint16_t> rings;
    for (int lasers : {16, 64})
      if (kitti::rings_from_scan_order(scan.points, lasers, rings) && rings.size() != scan.points.size())
        fuzz::fail("a ring per point was promised");
  } catch (const std::exception& e) {
    fuzz::require_named(e, path.string());
  }
  return 0;
}
