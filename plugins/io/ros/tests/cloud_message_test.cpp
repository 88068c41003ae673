#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "cloud_messages_ros.h"

namespace live = pnlidar::roslive;

TEST(CloudMessage, SegmentsCarryTheirClusterIndex) {
  const std::vector<live::CloudPoint> points = {{1.0f, 2.0f, 0.5f, 10.0f, 0.01f, 3, 0},
                                                {-4.0f, 0.25f, -0.7f, 200.0f, 0.05f, 15, 0},
                                                {12.5f, -3.0f, 1.0f, 0.0f, 0.09f, 0, 0}};
  const std::vector<std::uint32_t> segment = {0, 0, 5};
  sensor_msgs::PointCloud2 m;
  live::fill_segments_message(points.data(), segment.data(), points.size(), 2.0, "velodyne", m);
  ASSERT_EQ(m.fields.size(), 4u);
  EXPECT_EQ(m.fields[3].name, "cluster");
  EXPECT_EQ(m.point_step, 16u);
  float last[4];
  std::memcpy(last, m.data.data() + 2 * m.point_step, sizeof last);
  EXPECT_FLOAT_EQ(last[0], 12.5f);
  EXPECT_FLOAT_EQ(last[3], 5.0f);
}

TEST(CloudMessage, PointsKeepTheVelodyneDriverLayout) {
  const live::CloudPoint p{1.0f, 2.0f, 3.0f, 4.0f, 0.5f, 7, 0};
  sensor_msgs::PointCloud2 m;
  live::fill_points_message(&p, 1, 5.0, "velodyne", m);
  ASSERT_EQ(m.fields.size(), 6u);
  EXPECT_EQ(m.fields[5].name, "ring");
  EXPECT_EQ(m.fields[5].datatype, sensor_msgs::PointField::UINT16);
  EXPECT_EQ(m.fields[5].offset, 20u);
  EXPECT_TRUE(m.is_dense);
  EXPECT_EQ(m.header.stamp.sec, 5u);
}
