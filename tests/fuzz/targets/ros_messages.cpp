// ROS 1 message bodies as sources.rosbag and sources.ros decode them: sensor_msgs/PointCloud2
// (then converted to points), velodyne_msgs/VelodyneScan, nav_msgs/Odometry, tf2_msgs/TFMessage.

#include <cmath>

#include "fuzz_support.h"
#include "pnlidar/velodyne/ros1_messages.hpp"

namespace ros1 = pnlidar::velodyne::ros1;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  std::vector<pnlidar::velodyne::VelodynePoint> points;
  try {
    const ros1::PointCloud2 cloud = ros1::parse_point_cloud2(bytes);
    (void)ros1::convert_point_cloud2(cloud, 0.0, 1000.0, points);
    for (const auto& p : points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) pnlidar::fuzz::fail("a non-finite point was kept");
  } catch (const ros1::MessageError& e) {
    pnlidar::fuzz::require_named(e, "");
  }
  try {
    for (const auto& packet : ros1::parse_velodyne_scan(bytes).packets)
      if (packet.data.size() != pnlidar::velodyne::kPacketSize) pnlidar::fuzz::fail("a packet of the wrong size");
  } catch (const ros1::MessageError& e) {
    pnlidar::fuzz::require_named(e, "");
  }
  try {
    (void)ros1::parse_odometry(bytes);
  } catch (const ros1::MessageError& e) {
    pnlidar::fuzz::require_named(e, "");
  }
  try {
    (void)ros1::parse_tf_message(bytes);
  } catch (const ros1::MessageError& e) {
    pnlidar::fuzz::require_named(e, "");
  }
  return 0;
}
