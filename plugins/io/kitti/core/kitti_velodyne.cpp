#include "pnlidar/io/kitti_velodyne.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pnlidar::kitti {

static_assert(sizeof(VeloPoint) == 16, "a KITTI point is 16 bytes");

VeloScan read_velodyne_bin(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the scan");
  const auto size = std::size_t(in.tellg());
  if (size % sizeof(VeloPoint) != 0)
    throw std::runtime_error(file.string() + ": " + std::to_string(size) +
                             " bytes is not a whole number of 16-byte points (float32 x y z reflectance)");
  std::vector<VeloPoint> raw(size / sizeof(VeloPoint));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(size)))
    throw std::runtime_error(file.string() + ": read failed");
  // The format is little-endian, as the hosts we build for are.
  VeloScan scan;
  scan.points.reserve(raw.size());
  for (const VeloPoint& p : raw) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) scan.points.push_back(p);
    else ++scan.dropped_non_finite;
  }
  return scan;
}

bool rings_from_scan_order(const std::vector<VeloPoint>& points, int lasers, std::vector<std::uint16_t>& rings) {
  rings.clear();
  if (points.empty() || lasers <= 0) return false;
  constexpr float kRightSide = -1.5707964f;  // -90 deg
  std::vector<std::uint16_t> revolution(points.size());
  int current = 0;
  bool reached_right = false;
  float previous = std::atan2(points[0].y, points[0].x);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const float azimuth = std::atan2(points[i].y, points[i].x);
    if (azimuth < kRightSide) reached_right = true;
    if (reached_right && previous < 0.0f && azimuth >= 0.0f) {
      ++current;
      reached_right = false;
      if (current >= lasers) return false;
    }
    revolution[i] = std::uint16_t(current);
    previous = azimuth;
  }
  if (current + 1 != lasers) return false;
  rings.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) rings[i] = std::uint16_t(lasers - 1 - revolution[i]);
  return true;
}

}  // namespace pnlidar::kitti
