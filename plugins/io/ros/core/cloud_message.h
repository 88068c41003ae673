#pragma once

// pnlidar's points as sensor_msgs/PointCloud2, laid out as the Velodyne driver does (x, y, z,
// intensity, time as float32, ring as uint16), so RViz and the usual ROS tools read them and
// sources.ros reads them back unchanged. Plain C++17 header (see ros_session.h).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pnlidar::roslive {

// The 24-byte point layout of pnlidar::Point: copied into the message in one block.
struct CloudPoint {
  float x, y, z;
  float intensity;
  float time;  // seconds since the start of the sweep
  std::uint16_t ring;
  std::uint16_t reserved;
};
static_assert(sizeof(CloudPoint) == 24, "CloudPoint must match pnlidar::Point");

// The ROS 1 serialization of one unorganized cloud (height 1); `stamp` in seconds. Throws
// std::invalid_argument for a negative or non-finite stamp.
std::vector<std::uint8_t> serialize_points(const CloudPoint* points, std::size_t n, double stamp,
                                           const std::string& frame_id, std::uint32_t seq = 0);

// Publishes clouds on one topic; ensure_ros() must have run.
class CloudPublisher {
 public:
  CloudPublisher(const std::string& topic, std::uint32_t queue);
  ~CloudPublisher();
  CloudPublisher(const CloudPublisher&) = delete;
  CloudPublisher& operator=(const CloudPublisher&) = delete;

  void publish_points(const CloudPoint* points, std::size_t n, double stamp, const std::string& frame_id);
  // Points of segments: x, y, z and `cluster` (float32 index of each point's segment, for
  // RViz's intensity colouring).
  void publish_segments(const CloudPoint* points, const std::uint32_t* segment_of, std::size_t n, double stamp,
                        const std::string& frame_id);
  std::string topic() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::roslive
