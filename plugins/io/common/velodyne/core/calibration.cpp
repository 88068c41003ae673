#include "pnlidar/velodyne/calibration.hpp"

#include <algorithm>
#include <numeric>

namespace pnlidar::velodyne {

void assign_rings(Calibration& c) {
  std::vector<std::size_t> order(c.lasers.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return c.lasers[a].elevation_deg < c.lasers[b].elevation_deg;
  });
  c.ring.assign(c.lasers.size(), 0);
  for (std::size_t rank = 0; rank < order.size(); ++rank) c.ring[order[rank]] = std::uint16_t(rank);
}

namespace {

// VLP-32C user manual, vertical angles and azimuth offsets by laser id. The offsets are given
// as velodyne_pointcloud's rot_correction (the beam points at azimuth - rot_correction), which
// is the manual's offset with the opposite sign.
constexpr double kVlp32cElevation[32] = {
    -25.0,  -1.0,   -1.667, -15.639, -11.31, 0.0,   -0.667, -8.843, -7.254, 0.333,  -0.333,
    -6.148, -5.333, 1.333,  0.667,   -4.0,   -4.667, 1.667, 1.0,    -3.667, -3.333, 3.333,
    2.333,  -2.667, -3.0,   7.0,     4.667,  -2.333, -2.0,  15.0,   10.333, -1.333};
constexpr double kVlp32cRotCorrection[32] = {
    -1.4, 4.2,  -1.4, 1.4, -1.4, 1.4,  -4.2, 1.4,  -1.4, 4.2,  -1.4, 1.4,  -4.2, 1.4, -4.2, 1.4,
    -1.4, 4.2,  -1.4, 4.2, -4.2, 1.4,  -1.4, 1.4,  -1.4, 1.4,  -1.4, 4.2,  -4.2, 1.4, -1.4, 1.4};

}  // namespace

Calibration builtin_calibration(Model m) {
  Calibration c;
  if (m == Model::Vlp16) {
    c.source = "built-in VLP-16 table";
    c.distance_resolution_m = 0.002;
    c.lasers.resize(16);
    // Laser i fires at -15 + i for even i and at i for odd i: -15, 1, -13, 3, ..., -1, 15.
    for (int i = 0; i < 16; ++i) c.lasers[std::size_t(i)].elevation_deg = (i % 2 == 0) ? -15.0 + i : double(i);
  } else {
    c.source = "built-in VLP-32C table";
    c.distance_resolution_m = 0.004;
    c.lasers.resize(32);
    for (std::size_t i = 0; i < 32; ++i) {
      c.lasers[i].elevation_deg = kVlp32cElevation[i];
      c.lasers[i].azimuth_offset_deg = kVlp32cRotCorrection[i];
    }
  }
  assign_rings(c);
  return c;
}

Model model_of(const Calibration& c) { return c.lasers.size() == 16 ? Model::Vlp16 : Model::Vlp32c; }

}  // namespace pnlidar::velodyne
