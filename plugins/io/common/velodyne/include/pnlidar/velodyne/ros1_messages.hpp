#pragma once

// Reads the ROS 1 messages the rosbag source needs from their serialized bytes, so no
// generated message headers are needed: sensor_msgs/PointCloud2, velodyne_msgs/VelodyneScan,
// nav_msgs/Odometry and tf2_msgs/TFMessage. ROS 1 serialization is little-endian and packed;
// strings and variable arrays are a u32 count followed by their elements.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/velodyne/decoder.hpp"

namespace pnlidar::velodyne::ros1 {

class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Header {
  std::uint32_t seq = 0;
  double stamp = 0;  // seconds
  std::string frame_id;
};

struct PointField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  // 1 INT8, 2 UINT8, 3 INT16, 4 UINT16, 5 INT32, 6 UINT32, 7 FLOAT32, 8 FLOAT64
  std::uint32_t count = 0;
};

struct PointCloud2 {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;
  std::span<const std::uint8_t> data;  // points into the message bytes
  bool is_dense = false;
};

struct VelodynePacket {
  double stamp = 0;
  std::span<const std::uint8_t> data;  // 1206 bytes, into the message bytes
};

struct VelodyneScan {
  Header header;
  std::vector<VelodynePacket> packets;
};

// A pose in a parent frame, as odometry and tf give it.
struct StampedPose {
  double stamp = 0;
  std::string frame_id, child_frame_id;
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

// Each throws MessageError saying what was cut short or inconsistent.
PointCloud2 parse_point_cloud2(std::span<const std::uint8_t> bytes);
VelodyneScan parse_velodyne_scan(std::span<const std::uint8_t> bytes);
StampedPose parse_odometry(std::span<const std::uint8_t> bytes);
std::vector<StampedPose> parse_tf_message(std::span<const std::uint8_t> bytes);

struct CloudConversion {
  bool has_intensity = false, has_ring = false, has_time = false;
  std::size_t skipped_invalid = 0;  // NaN or infinite coordinates, or a ring that is no ring number
  std::size_t skipped_range = 0;
};

// Appends the cloud's points that lie within [min_range, max_range] (metres from the
// origin) to `out`. Fields x, y, z are required; intensity, ring and time (seconds relative
// to the cloud's stamp) are read when present, of any numeric datatype and offset.
CloudConversion convert_point_cloud2(const PointCloud2& cloud, double min_range_m, double max_range_m,
                                     std::vector<VelodynePoint>& out);

// Roll, pitch, yaw (radians) of a unit quaternion.
void quaternion_to_rpy(double qx, double qy, double qz, double qw, double& roll, double& pitch,
                       double& yaw);

}  // namespace pnlidar::velodyne::ros1
