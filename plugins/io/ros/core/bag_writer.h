#pragma once

// A ROS 1 bag being written: clouds as PointCloud2 and the sensor's pose as /tf and
// nav_msgs/Odometry. Plain C++17 header (see ros_session.h).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "cloud_message.h"

namespace pnlidar::roslive {

struct StampedPose {
  double stamp = 0;
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
};

class BagWriter {
 public:
  // Throws std::runtime_error naming the file when it cannot be written.
  explicit BagWriter(const std::string& file);
  ~BagWriter();  // closes (indexes) the bag
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  void write_points(const std::string& topic, const CloudPoint* points, std::size_t n, double stamp,
                    const std::string& frame_id, std::uint32_t seq);
  // The transform parent -> child on /tf.
  void write_tf(const StampedPose& pose, const std::string& parent, const std::string& child);
  void write_odometry(const std::string& topic, const StampedPose& pose, const std::string& parent,
                      const std::string& child);
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::roslive
