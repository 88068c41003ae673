#pragma once

// Serializes ROS 1 messages by hand for tests (the inverse of ros1_messages.cpp).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace pnlidar::velodyne::testing {

class Ros1Writer {
 public:
  template <class T>
  Ros1Writer& value(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
    return *this;
  }
  Ros1Writer& string(const std::string& s) {
    value(std::uint32_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
    return *this;
  }
  Ros1Writer& time(double t) {
    auto sec = std::uint32_t(t);
    return value(sec).value(std::uint32_t((t - sec) * 1e9 + 0.5));
  }
  Ros1Writer& header(std::uint32_t seq, double stamp, const std::string& frame) {
    return value(seq).time(stamp).string(frame);
  }
  Ros1Writer& raw(const std::uint8_t* p, std::size_t n) {
    bytes.insert(bytes.end(), p, p + n);
    return *this;
  }
  // A pose: position then orientation quaternion (x, y, z, w).
  Ros1Writer& pose(double x, double y, double z, double qx, double qy, double qz, double qw) {
    return value(x).value(y).value(z).value(qx).value(qy).value(qz).value(qw);
  }
  std::vector<std::uint8_t> bytes;
};

struct CloudField {
  std::string name;
  std::uint32_t offset;
  std::uint8_t datatype;
};

// A PointCloud2 of `width` x 1 points with the given fields and raw point bytes.
inline std::vector<std::uint8_t> point_cloud2(double stamp, const std::vector<CloudField>& fields,
                                              std::uint32_t point_step, std::uint32_t width,
                                              const std::vector<std::uint8_t>& data, bool bigendian = false) {
  Ros1Writer w;
  w.header(7, stamp, "velodyne").value(std::uint32_t(1)).value(width);
  w.value(std::uint32_t(fields.size()));
  for (const CloudField& f : fields) w.string(f.name).value(f.offset).value(f.datatype).value(std::uint32_t(1));
  w.value(std::uint8_t(bigendian)).value(point_step).value(point_step * width);
  w.value(std::uint32_t(data.size())).raw(data.data(), data.size()).value(std::uint8_t(0));
  return w.bytes;
}

// nav_msgs/Odometry with zero covariances and twist.
inline std::vector<std::uint8_t> odometry(double stamp, double x, double y, double yaw) {
  Ros1Writer w;
  w.header(0, stamp, "odom").string("base_link");
  w.pose(x, y, 0, 0, 0, std::sin(yaw / 2), std::cos(yaw / 2));
  for (int i = 0; i < 36 + 6 + 36; ++i) w.value(0.0);
  return w.bytes;
}

}  // namespace pnlidar::velodyne::testing
