#pragma once

// Test-only: the VelodyneScan messages of a ROS 2 bag (rosbag2 sqlite3 storage, CDR), read
// with sqlite3 and a hand-written CDR parser, as nebula's decoder tests store them.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pnlidar::velodyne::testing {

struct Ros2VelodynePacket {
  double stamp = 0;
  std::array<std::uint8_t, 1206> data{};
};

struct Ros2VelodyneScan {
  std::int64_t bag_time_ns = 0;  // the bag's receive time
  double stamp = 0;
  std::string frame_id;
  std::vector<Ros2VelodynePacket> packets;
};

// Every message on `topic`, in time order. Throws std::runtime_error naming the file.
std::vector<Ros2VelodyneScan> read_ros2_velodyne_scans(const std::filesystem::path& db3, const std::string& topic);

}  // namespace pnlidar::velodyne::testing
