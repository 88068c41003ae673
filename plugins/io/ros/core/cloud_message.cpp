#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include <ros/serialization.h>
#include <sensor_msgs/PointField.h>

#include "cloud_messages_ros.h"

namespace pnlidar::roslive {

namespace {

void add_field(sensor_msgs::PointCloud2& m, const char* name, std::uint32_t offset, std::uint8_t type) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  m.fields.push_back(f);
}

void start(sensor_msgs::PointCloud2& m, std::size_t n, std::uint32_t step, double stamp, const std::string& frame) {
  m.header.stamp = to_ros_time(stamp);
  m.header.frame_id = frame;
  m.height = 1;
  m.width = std::uint32_t(n);
  m.fields.clear();
  m.is_bigendian = false;
  m.point_step = step;
  m.row_step = step * std::uint32_t(n);
  m.is_dense = true;  // pnlidar clouds hold finite points only
  m.data.resize(std::size_t(m.row_step));
}

}  // namespace

ros::Time to_ros_time(double stamp) {
  if (!std::isfinite(stamp) || stamp < 0) throw std::invalid_argument("stamp " + std::to_string(stamp) + " is not a ROS time");
  ros::Time t;
  t.fromSec(stamp);
  return t;
}

void fill_points_message(const CloudPoint* points, std::size_t n, double stamp, const std::string& frame_id,
                         sensor_msgs::PointCloud2& out) {
  using F = sensor_msgs::PointField;
  start(out, n, sizeof(CloudPoint), stamp, frame_id);
  add_field(out, "x", offsetof(CloudPoint, x), F::FLOAT32);
  add_field(out, "y", offsetof(CloudPoint, y), F::FLOAT32);
  add_field(out, "z", offsetof(CloudPoint, z), F::FLOAT32);
  add_field(out, "intensity", offsetof(CloudPoint, intensity), F::FLOAT32);
  add_field(out, "time", offsetof(CloudPoint, time), F::FLOAT32);
  add_field(out, "ring", offsetof(CloudPoint, ring), F::UINT16);
  if (n > 0) std::memcpy(out.data.data(), points, n * sizeof(CloudPoint));
}

void fill_segments_message(const CloudPoint* points, const std::uint32_t* segment_of, std::size_t n, double stamp,
                           const std::string& frame_id, sensor_msgs::PointCloud2& out) {
  using F = sensor_msgs::PointField;
  start(out, n, 16, stamp, frame_id);
  add_field(out, "x", 0, F::FLOAT32);
  add_field(out, "y", 4, F::FLOAT32);
  add_field(out, "z", 8, F::FLOAT32);
  add_field(out, "cluster", 12, F::FLOAT32);
  std::uint8_t* dst = out.data.data();
  for (std::size_t i = 0; i < n; ++i, dst += 16) {
    const float v[4] = {points[i].x, points[i].y, points[i].z, float(segment_of[i])};
    std::memcpy(dst, v, sizeof v);
  }
}

std::vector<std::uint8_t> serialize_points(const CloudPoint* points, std::size_t n, double stamp,
                                           const std::string& frame_id, std::uint32_t seq) {
  sensor_msgs::PointCloud2 m;
  fill_points_message(points, n, stamp, frame_id, m);
  m.header.seq = seq;
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(bytes.data(), std::uint32_t(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

}  // namespace pnlidar::roslive
