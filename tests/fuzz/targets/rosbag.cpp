// ROS 1 bags as sources.rosbag reads them: indexed through librosbag_storage, else record by
// record; every message of every topic, decoded by its datatype.

#include "fuzz_support.h"
#include "pnlidar/velodyne/ros1_messages.hpp"
#include "pnlidar/io/ros1_bag.hpp"

namespace v = pnlidar::velodyne;

namespace {

void decode(const v::Ros1BagReader::Message& m) {
  std::vector<v::VelodynePoint> points;
  try {
    if (*m.datatype == "sensor_msgs/PointCloud2")
      (void)v::ros1::convert_point_cloud2(v::ros1::parse_point_cloud2(m.bytes), 0.0, 1000.0, points);
    else if (*m.datatype == "velodyne_msgs/VelodyneScan")
      (void)v::ros1::parse_velodyne_scan(m.bytes);
    else if (*m.datatype == "nav_msgs/Odometry")
      (void)v::ros1::parse_odometry(m.bytes);
    else if (*m.datatype == "tf2_msgs/TFMessage")
      (void)v::ros1::parse_tf_message(m.bytes);
  } catch (const v::ros1::MessageError& e) {
    pnlidar::fuzz::require_named(e, "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static pnlidar::fuzz::InputFile file("input.bag");
  const auto& path = file.write(data, size);
  try {
    v::Ros1BagReader bag(path);
    std::vector<std::string> topics;
    for (const auto& t : bag.topics()) topics.push_back(t.name);
    bag.select(topics);
    v::Ros1BagReader::Message m;
    while (bag.next(m)) decode(m);
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, path.string());
  }
  return 0;
}
