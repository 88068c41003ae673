#pragma once

// One LiDAR scan as stored in a PCD file, and the functions that read and write it.
// Framework-free; PCL stays inside pcd_read.cpp so that nothing including this header
// pays for it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pnlidar::pcd {

struct ScanPoint {
  float x = 0, y = 0, z = 0;
  float intensity = 0;   // as stored (any numeric type), not rescaled
  float time = 0;        // seconds since the start of the sweep
  std::uint16_t ring = 0;
};

struct Scan {
  std::vector<ScanPoint> points;  // finite coordinates only
  bool has_ring = false;
  bool has_time = false;
  // Per-point ground truth, stored as the extra fields `instance` (int32) and `label`
  // (uint8); either empty or one entry per point.
  std::vector<std::int32_t> instance;
  std::vector<std::uint8_t> label;
  // Points the file held with a NaN or infinite coordinate, left out of `points`.
  std::size_t dropped_non_finite = 0;
};

// Reads an ascii, binary or binary_compressed PCD file with at least x, y and z. Known
// optional fields: intensity (any numeric type); ring or channel; time, t or time_stamp
// (floating point: seconds; integer: nanoseconds); instance and label. Others are ignored.
// Throws std::runtime_error naming the file (and the header line) on bad input.
Scan read_pcd(const std::filesystem::path& file);

// The whole content of a binary PCD file holding `scan`: fields x y z intensity, then ring
// and time when the scan has them, then instance and label when it carries per-point truth.
// Readable by any PCD reader as pcl::PointXYZI (extra fields are skipped by name).
std::string encode_pcd_binary(const Scan& scan);

}  // namespace pnlidar::pcd
