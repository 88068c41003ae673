#include "pnlidar/velodyne/ros1_messages.hpp"

#include <cmath>
#include <cstring>

namespace pnlidar::velodyne::ros1 {

namespace {

// Sequential little-endian reader over one message; every read is bounds-checked.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> b) : b_(b) {}

  std::span<const std::uint8_t> bytes(std::size_t n, const char* what) {
    if (b_.size() - pos_ < n)
      throw MessageError(std::string("message cut short reading ") + what + " at byte " +
                         std::to_string(pos_) + " of " + std::to_string(b_.size()));
    auto s = b_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  T value(const char* what) {
    T v;
    std::memcpy(&v, bytes(sizeof(T), what).data(), sizeof(T));  // the host is little-endian
    return v;
  }
  std::uint32_t count(const char* what, std::size_t element_size) {
    std::uint32_t n = value<std::uint32_t>(what);
    if (element_size > 0 && std::uint64_t(n) * element_size > b_.size() - pos_)
      throw MessageError(std::string(what) + " claims " + std::to_string(n) +
                         " elements, more than the message holds");
    return n;
  }
  std::string string(const char* what) {
    auto s = bytes(count(what, 1), what);
    return std::string(s.begin(), s.end());
  }
  double time(const char* what) {
    auto sec = value<std::uint32_t>(what);
    auto nsec = value<std::uint32_t>(what);
    return double(sec) + double(nsec) * 1e-9;
  }
  Header header() {
    Header h;
    h.seq = value<std::uint32_t>("header.seq");
    h.stamp = time("header.stamp");
    h.frame_id = string("header.frame_id");
    return h;
  }
  void pose(StampedPose& p, const char* what) {
    p.x = value<double>(what);
    p.y = value<double>(what);
    p.z = value<double>(what);
    p.qx = value<double>(what);
    p.qy = value<double>(what);
    p.qz = value<double>(what);
    p.qw = value<double>(what);
  }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
};

}  // namespace

PointCloud2 parse_point_cloud2(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  PointCloud2 c;
  c.header = r.header();
  c.height = r.value<std::uint32_t>("height");
  c.width = r.value<std::uint32_t>("width");
  std::uint32_t n = r.count("fields", 13);
  c.fields.resize(n);
  for (PointField& f : c.fields) {
    f.name = r.string("field name");
    f.offset = r.value<std::uint32_t>("field offset");
    f.datatype = r.value<std::uint8_t>("field datatype");
    f.count = r.value<std::uint32_t>("field count");
  }
  c.is_bigendian = r.value<std::uint8_t>("is_bigendian") != 0;
  c.point_step = r.value<std::uint32_t>("point_step");
  c.row_step = r.value<std::uint32_t>("row_step");
  c.data = r.bytes(r.count("data", 1), "data");
  c.is_dense = r.value<std::uint8_t>("is_dense") != 0;
  const std::uint64_t needed = std::uint64_t(c.height) * c.row_step;
  if (c.data.size() < needed || std::uint64_t(c.width) * c.point_step > c.row_step)
    throw MessageError("PointCloud2 data holds " + std::to_string(c.data.size()) + " bytes, less than " +
                       std::to_string(c.height) + " rows of " + std::to_string(c.width) + " points of " +
                       std::to_string(c.point_step) + " bytes (row_step " + std::to_string(c.row_step) + ")");
  return c;
}

VelodyneScan parse_velodyne_scan(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  VelodyneScan s;
  s.header = r.header();
  std::uint32_t n = r.count("packets", 8 + kPacketSize);
  s.packets.resize(n);
  for (VelodynePacket& p : s.packets) {
    p.stamp = r.time("packet stamp");
    p.data = r.bytes(kPacketSize, "packet data");  // uint8[1206]: a fixed array, no count
  }
  return s;
}

StampedPose parse_odometry(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  StampedPose p;
  Header h = r.header();
  p.stamp = h.stamp;
  p.frame_id = std::move(h.frame_id);
  p.child_frame_id = r.string("child_frame_id");
  r.pose(p, "pose");  // the covariance and the twist that follow are not needed
  return p;
}

std::vector<StampedPose> parse_tf_message(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  std::vector<StampedPose> out(r.count("transforms", 4 + 8 + 4 + 4 + 56));
  for (StampedPose& p : out) {
    Header h = r.header();
    p.stamp = h.stamp;
    p.frame_id = std::move(h.frame_id);
    p.child_frame_id = r.string("child_frame_id");
    r.pose(p, "transform");
  }
  return out;
}

void quaternion_to_rpy(double qx, double qy, double qz, double qw, double& roll, double& pitch,
                       double& yaw) {
  roll = std::atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy));
  const double s = 2 * (qw * qy - qz * qx);
  pitch = std::abs(s) >= 1 ? std::copysign(3.14159265358979323846 / 2, s) : std::asin(s);
  yaw = std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
}

}  // namespace pnlidar::velodyne::ros1
