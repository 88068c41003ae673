#pragma once

// KITTI Velodyne scans (velodyne/NNNNNN.bin): float32 x y z reflectance per point,
// little-endian, LiDAR frame (x forward, y left, z up), reflectance 0..1. No ring field.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace pnlidar::kitti {

struct VeloPoint {
  float x, y, z, reflectance;
};

struct VeloScan {
  std::vector<VeloPoint> points;     // finite coordinates only
  std::size_t dropped_non_finite = 0;
};

// Throws std::runtime_error naming the file when it cannot be read or its size is not a
// multiple of 16 bytes.
VeloScan read_velodyne_bin(const std::filesystem::path& file);

// The laser of each point, 0 = lowest beam, from the order of the points: KITTI stores each
// laser's revolution in turn, top laser first, each starting at the front (azimuth 0) and
// turning left. A new laser starts where the azimuth crosses 0 again after the laser has
// been round to the right-hand side (azimuth below -90 deg), which ignores jitter about 0.
// Returns false (and leaves `rings` empty) unless exactly `lasers` revolutions are found.
bool rings_from_scan_order(const std::vector<VeloPoint>& points, int lasers, std::vector<std::uint16_t>& rings);

}  // namespace pnlidar::kitti
