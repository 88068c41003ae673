#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/ros1_messages.hpp"
#include "ros1_writer.hpp"
#include "synthetic_packets.hpp"

namespace pnlidar::velodyne::ros1 {
namespace {

using velodyne::testing::CloudField;
using velodyne::testing::Ros1Writer;

template <class T>
void put(std::vector<std::uint8_t>& v, std::size_t at, T x, bool swap = false) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  std::memcpy(v.data() + at, b, sizeof(T));
}

TEST(PointCloud2, ReadsFieldsOfAnyTypeAndOffsetAndSkipsNaN) {
  // x,y,z as float64 at 0/8/16, intensity uint8 at 24, ring uint16 at 26, time float32 at 28.
  const std::vector<CloudField> fields = {{"x", 0, 8}, {"y", 8, 8}, {"z", 16, 8},
                                          {"intensity", 24, 2}, {"ring", 26, 4}, {"time", 28, 7}};
  const std::uint32_t step = 32, n = 4;
  std::vector<std::uint8_t> data(step * n);
  const double xs[n] = {1.0, std::numeric_limits<double>::quiet_NaN(), 0.1, 50.0};
  for (std::uint32_t i = 0; i < n; ++i) {
    put(data, i * step + 0, xs[i]);
    put(data, i * step + 8, 2.0);
    put(data, i * step + 16, -0.5);
    put(data, i * step + 24, std::uint8_t(10 * i));
    put(data, i * step + 26, std::uint16_t(i + 3));
    put(data, i * step + 28, 0.01f * float(i));
  }
  auto bytes = velodyne::testing::point_cloud2(12.5, fields, step, n, data);
  PointCloud2 c = parse_point_cloud2(bytes);
  EXPECT_EQ(c.header.frame_id, "velodyne");
  EXPECT_DOUBLE_EQ(c.header.stamp, 12.5);
  std::vector<VelodynePoint> out;
  CloudConversion r = convert_point_cloud2(c, 0.4, 30.0, out);
  EXPECT_TRUE(r.has_ring && r.has_time && r.has_intensity);
  EXPECT_EQ(r.skipped_invalid, 1u);
  EXPECT_EQ(r.skipped_range, 1u);  // 50 m; 0.1 m is 2.06 m from the origin and kept
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0].x, 1.0f);
  EXPECT_FLOAT_EQ(out[0].z, -0.5f);
  EXPECT_EQ(out[1].ring, 5);
  EXPECT_FLOAT_EQ(out[1].intensity, 20.0f);
  EXPECT_FLOAT_EQ(out[1].time, 0.02f);
}

TEST(PointCloud2, BigEndianAndMissingOptionalFields) {
  const std::vector<CloudField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}};
  std::vector<std::uint8_t> data(12);
  put(data, 0, 3.0f, true);
  put(data, 4, 4.0f, true);
  put(data, 8, 0.0f, true);
  auto bytes = velodyne::testing::point_cloud2(1, fields, 12, 1, data, true);
  std::vector<VelodynePoint> out;
  CloudConversion r = convert_point_cloud2(parse_point_cloud2(bytes), 0, 100, out);
  EXPECT_FALSE(r.has_ring || r.has_time || r.has_intensity);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out[0].y, 4.0f);
}

// Found by fuzzing: a float ring beyond uint16 (or negative, or NaN) has no uint16 value (UB).
TEST(PointCloud2, APointWhoseRingIsNoRingNumberIsSkippedAndCounted) {
  const std::vector<CloudField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"ring", 12, 7}};
  const float rings[] = {3.0f, -1.07e8f, 70000.0f, std::numeric_limits<float>::quiet_NaN()};
  std::vector<std::uint8_t> data(16 * 4);
  for (std::uint32_t i = 0; i < 4; ++i) {
    put(data, i * 16 + 0, 5.0f);
    put(data, i * 16 + 4, 1.0f);
    put(data, i * 16 + 8, 0.0f);
    put(data, i * 16 + 12, rings[i]);
  }
  std::vector<VelodynePoint> out;
  const CloudConversion r = convert_point_cloud2(parse_point_cloud2(velodyne::testing::point_cloud2(1, fields, 16, 4, data)),
                                                 0, 100, out);
  EXPECT_EQ(r.skipped_invalid, 3u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].ring, 3);
}

TEST(PointCloud2, ReportsBrokenMessages) {
  const std::vector<CloudField> fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}};
  std::vector<std::uint8_t> data(24);
  auto good = velodyne::testing::point_cloud2(1, fields, 12, 2, data);
  auto truncated = good;
  truncated.resize(truncated.size() - 10);
  EXPECT_THROW(parse_point_cloud2(truncated), MessageError);
  auto too_wide = velodyne::testing::point_cloud2(1, fields, 12, 3, data);  // 3 points, 2 sent
  EXPECT_THROW(parse_point_cloud2(too_wide), MessageError);
  auto no_z = velodyne::testing::point_cloud2(1, {{"x", 0, 7}, {"y", 4, 7}}, 12, 2, data);
  std::vector<VelodynePoint> out;
  try {
    convert_point_cloud2(parse_point_cloud2(no_z), 0, 100, out);
    ADD_FAILURE();
  } catch (const MessageError& e) {
    EXPECT_STREQ(e.what(), "PointCloud2 has no field 'z'");
  }
  auto outside = velodyne::testing::point_cloud2(1, {{"x", 0, 7}, {"y", 4, 7}, {"z", 10, 7}}, 12, 2, data);
  EXPECT_THROW(convert_point_cloud2(parse_point_cloud2(outside), 0, 100, out), MessageError);
}

TEST(VelodyneScan, ReadsPacketsAndTheirStamps) {
  auto packet = velodyne::testing::empty_packet();
  Ros1Writer w;
  w.header(1, 5.0, "velodyne").value(std::uint32_t(2));
  w.time(5.25).raw(packet.data(), packet.size());
  w.time(5.5).raw(packet.data(), packet.size());
  VelodyneScan s = parse_velodyne_scan(w.bytes);
  ASSERT_EQ(s.packets.size(), 2u);
  EXPECT_NEAR(s.packets[1].stamp, 5.5, 1e-9);
  EXPECT_EQ(s.packets[0].data.size(), kPacketSize);
  EXPECT_FALSE(check_packet(s.packets[1].data));
  auto cut = w.bytes;
  cut.resize(cut.size() - 1);
  EXPECT_THROW(parse_velodyne_scan(cut), MessageError);
  Ros1Writer lying;
  lying.header(1, 5.0, "velodyne").value(std::uint32_t(1000000));
  EXPECT_THROW(parse_velodyne_scan(lying.bytes), MessageError);
}

TEST(Poses, OdometryAndTf) {
  StampedPose o = parse_odometry(velodyne::testing::odometry(3.0, 1.0, 2.0, 0.5));
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(o.x, 1.0);
  double roll, pitch, yaw;
  quaternion_to_rpy(o.qx, o.qy, o.qz, o.qw, roll, pitch, yaw);
  EXPECT_NEAR(yaw, 0.5, 1e-12);
  EXPECT_NEAR(roll, 0.0, 1e-12);
  Ros1Writer tf;
  tf.value(std::uint32_t(2));
  tf.header(0, 4.0, "odom").string("base_link").pose(5, 6, 0, 0, 0, 0, 1);
  tf.header(0, 4.0, "base_link").string("velodyne").pose(0, 0, 0.8, 0, 0, 0, 1);
  auto transforms = parse_tf_message(tf.bytes);
  ASSERT_EQ(transforms.size(), 2u);
  EXPECT_EQ(transforms[1].child_frame_id, "velodyne");
  EXPECT_DOUBLE_EQ(transforms[0].y, 6.0);
}

}  // namespace
}  // namespace pnlidar::velodyne::ros1
