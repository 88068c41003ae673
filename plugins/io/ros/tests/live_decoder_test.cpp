// The live source's decoding, without a ROS master: serialized messages in, scans out.

#include "live_decoder.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "cloud_message.h"
#include "ros1_writer.hpp"
#include "synthetic_packets.hpp"

namespace pio = pnlidar::plugins::ros_io;
namespace live = pnlidar::roslive;
namespace vt = pnlidar::velodyne::testing;

namespace {

pio::LiveDecoder decoder() {
  pnlidar::plugins::velodyne_io::DecodingSetup s;
  s.model = "auto";
  s.options.min_range_m = 0.4;
  s.options.max_range_m = 130;
  return pio::LiveDecoder(s, "");
}

live::RawMessage message(std::string type, std::vector<std::uint8_t> bytes) {
  return {std::move(type), std::move(bytes), 42.0};
}

// One VelodyneScan message holding `packets` (velodyne_driver sends one per rotation).
std::vector<std::uint8_t> velodyne_scan(const std::vector<vt::PacketBytes>& packets, double stamp) {
  vt::Ros1Writer w;
  w.header(1, stamp, "velodyne").value(std::uint32_t(packets.size()));
  for (std::size_t i = 0; i < packets.size(); ++i) w.time(stamp + 0.001 * double(i)).raw(packets[i].data(), packets[i].size());
  return w.bytes;
}

}  // namespace

TEST(LiveDecoder, APointCloud2IsOneScanWithItsFrameStampAndArrival) {
  const std::vector<live::CloudPoint> points = {{1, 2, 0, 5, 0, 1, 0}, {3, 0, 1, 9, 0, 2, 0}};
  auto d = decoder();
  const auto out = d.decode(message("sensor_msgs/PointCloud2", live::serialize_points(points.data(), 2, 7.5, "lidar")));
  ASSERT_TRUE(out.problem.empty()) << out.problem;
  ASSERT_EQ(out.scans.size(), 1u);
  EXPECT_EQ(out.scans[0]->points.size(), 2u);
  EXPECT_EQ(out.scans[0]->header.sensor, "lidar");
  EXPECT_DOUBLE_EQ(out.scans[0]->header.stamp, 7.5);
  EXPECT_DOUBLE_EQ(out.scans[0]->header.received, 42.0);
}

TEST(LiveDecoder, RawPacketsBecomeOneScanPerRotation) {
  vt::SpinningSensor sensor;  // VLP-16 at 600 rpm: 75.4 packets a rotation
  const auto packets = sensor.packets(400);
  auto d = decoder();
  std::size_t scans = 0, points = 0;
  // Five messages of 80 packets: rotations complete as the packets arrive.
  for (int m = 0; m < 5; ++m) {
    std::vector<vt::PacketBytes> part(packets.begin() + m * 80, packets.begin() + (m + 1) * 80);
    const auto out = d.decode(message("velodyne_msgs/VelodyneScan", velodyne_scan(part, 1.0 + 0.1 * m)));
    ASSERT_TRUE(out.problem.empty()) << out.problem;
    for (const auto& s : out.scans) {
      EXPECT_EQ(s->header.sensor, "velodyne");
      EXPECT_TRUE(s->has_ring);
      points += s->points.size();
    }
    scans += out.scans.size();
  }
  EXPECT_GE(scans, 4u);  // 400 packets: five rotations begun, the last one still open
  EXPECT_GT(points, 4u * 20000u);
}

TEST(LiveDecoder, SaysWhyAMessageCannotBeRead) {
  auto d = decoder();
  EXPECT_NE(d.decode(message("sensor_msgs/LaserScan", {1, 2, 3})).problem.find("sensor_msgs/LaserScan"), std::string::npos);
  const auto cut = d.decode(message("sensor_msgs/PointCloud2", {1, 2, 3}));
  EXPECT_FALSE(cut.problem.empty());
  EXPECT_TRUE(cut.scans.empty());
  const std::vector<std::uint8_t> no_xyz = vt::point_cloud2(1.0, {{"a", 0, 7}}, 4, 1, {0, 0, 128, 63});
  EXPECT_NE(d.decode(message("sensor_msgs/PointCloud2", no_xyz)).problem.find("no field 'x'"), std::string::npos);
}

TEST(LiveDecoder, CountsPointsThatAreNotFinite) {
  std::vector<std::uint8_t> data(24, 0);
  const float nan = std::nanf(""), four = 4.0f;
  std::memcpy(data.data(), &nan, 4);
  std::memcpy(data.data() + 12, &four, 4);
  const auto bytes = vt::point_cloud2(1.0, {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}}, 12, 2, data);
  auto d = decoder();
  const auto out = d.decode(message("sensor_msgs/PointCloud2", bytes));
  ASSERT_EQ(out.scans.size(), 1u);
  EXPECT_EQ(out.scans[0]->points.size(), 1u);
  EXPECT_EQ(out.invalid_points, 1u);
}
