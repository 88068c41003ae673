#pragma once

#include <cstdint>
#include <string>

namespace pnlidar {

// The sensor's pose in a fixed world frame (from odometry), on a flat floor lifted to the
// sensor's height; roll and pitch are kept for sources that know them.
struct Pose3 {
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0;  // radians
};

// What every frame-level payload carries: which scan it belongs to and where the sensor was.
struct FrameHeader {
  std::uint64_t sequence = 0;  // scan number from the source
  double stamp = 0;            // seconds (source time base)
  Pose3 sensor_pose;           // world frame; identity when the source has no odometry
  bool has_pose = false;
  std::string sensor;          // e.g. "vlp16"; a live ROS source puts the message's frame_id here
  // When a live source received the scan: CLOCK_MONOTONIC seconds (std::chrono::steady_clock
  // on Linux), so a sink can tell the latency from message-in to its output. 0 from files.
  double received = 0;
};

}  // namespace pnlidar
