#pragma once

#include <cstdint>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/frame_header.h"

namespace pnlidar {

// One LiDAR return in the sensor frame (x forward, y left, z up, metres). The layout is
// fixed at 24 bytes with no padding, so sources can fill it in bulk.
struct Point {
  float x, y, z;
  float intensity;      // 0..255
  float time;           // seconds since the start of the sweep (0 when unknown)
  std::uint16_t ring;   // laser index, 0 = lowest beam
  std::uint16_t reserved;
};
static_assert(sizeof(Point) == 24, "Point must stay 24 bytes");

// One scan. Points with no return are not stored: every point is finite.
struct PNLIDAR_API PointCloud : Payload {
  PNLIDAR_PAYLOAD("pnlidar.PointCloud");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::vector<Point> points;
  bool has_ring = true;
  bool has_time = false;
  // For a cloud derived from another (ground removed, cropped): for each point, its index in
  // the source's original scan, so per-point ground truth and outputs stay aligned with it.
  // Empty when this is the original scan (point i is point i).
  std::vector<std::uint32_t> source_index;

  std::uint32_t original_index(std::size_t i) const {
    return source_index.empty() ? std::uint32_t(i) : source_index[i];
  }
};

}  // namespace pnlidar
