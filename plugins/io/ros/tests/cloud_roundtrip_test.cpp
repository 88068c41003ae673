#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cloud_message.h"
#include "pnlidar/velodyne/ros1_messages.hpp"

namespace live = pnlidar::roslive;
namespace v = pnlidar::velodyne;

// What sinks.ros and sinks.rosbag write must read back through the parser sources.ros and
// sources.rosbag use. (C++20: the parser's span; the serializer's header is plain C++17.)
TEST(CloudMessage, PointsRoundTripThroughTheRos1Parser) {
  const std::vector<live::CloudPoint> points = {{1.0f, 2.0f, 0.5f, 10.0f, 0.01f, 3, 0},
                                                {-4.0f, 0.25f, -0.7f, 200.0f, 0.05f, 15, 0},
                                                {12.5f, -3.0f, 1.0f, 0.0f, 0.09f, 0, 0}};
  const auto bytes = live::serialize_points(points.data(), points.size(), 1600000000.25, "velodyne", 9);
  const v::ros1::PointCloud2 parsed = v::ros1::parse_point_cloud2(bytes);
  EXPECT_EQ(parsed.header.frame_id, "velodyne");
  EXPECT_EQ(parsed.header.seq, 9u);
  EXPECT_NEAR(parsed.header.stamp, 1600000000.25, 1e-6);
  EXPECT_EQ(parsed.width, 3u);
  EXPECT_EQ(parsed.point_step, 24u);
  std::vector<v::VelodynePoint> back;
  const auto c = v::ros1::convert_point_cloud2(parsed, 0.0, 1000.0, back);
  EXPECT_TRUE(c.has_ring);
  EXPECT_TRUE(c.has_time);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(back[i].x, points[i].x);
    EXPECT_FLOAT_EQ(back[i].y, points[i].y);
    EXPECT_FLOAT_EQ(back[i].z, points[i].z);
    EXPECT_FLOAT_EQ(back[i].intensity, points[i].intensity);
    EXPECT_EQ(back[i].ring, points[i].ring);
  }
}

TEST(CloudMessage, RefusesTimesRos1CannotHold) {
  EXPECT_THROW(live::serialize_points(nullptr, 0, -1.0, "velodyne"), std::invalid_argument);
  EXPECT_THROW(live::serialize_points(nullptr, 0, std::nan(""), "velodyne"), std::invalid_argument);
  const auto empty = live::serialize_points(nullptr, 0, 0.0, "velodyne");  // an empty cloud is a cloud
  EXPECT_EQ(v::ros1::parse_point_cloud2(empty).width, 0u);
}
