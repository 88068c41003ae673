#include "markers_ros.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace live = pnlidar::roslive;
using visualization_msgs::Marker;

namespace {

live::MarkerFrame frame_with_two_tracks() {
  live::MarkerFrame f;
  f.stamp = 10.5;
  f.sensor_frame = "velodyne";
  f.track_frame = "odom";
  f.clusters = {{{0, 0, 0}, {1, 1, 2}}, {{3, 3, 0}, {4, 4, 1}}};
  f.detections = {{{{0, 0, 0}, {1, 1, 2}}, 0.9f, true}, {{{3, 3, 0}, {4, 4, 1}}, 0.1f, false}};
  f.tracks = {{7, 1.0, 2.0, 1.0, 0.0, true, {{0.0, 2.0}, {0.5, 2.0}, {1.0, 2.0}}},
              {8, 5.0, 5.0, 0.0, 0.0, false, {}}};
  return f;
}

std::map<std::string, int> count_by_namespace(const visualization_msgs::MarkerArray& a) {
  std::map<std::string, int> n;
  for (const Marker& m : a.markers) ++n[m.action == Marker::DELETEALL ? "<deleteall>" : m.ns];
  return n;
}

}  // namespace

TEST(Markers, OneFrameClearsThenDrawsClustersDetectionsAndTracks) {
  const auto a = live::make_markers(frame_with_two_tracks());
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers.front().action, Marker::DELETEALL);  // what vanished vanishes in RViz too
  const auto n = count_by_namespace(a);
  EXPECT_EQ(n.at("clusters"), 1);    // one line list for every box
  EXPECT_EQ(n.at("detections"), 2);  // seen, and called human
  EXPECT_EQ(n.at("tracks"), 2);
  EXPECT_EQ(n.at("track_ids"), 2);
  EXPECT_EQ(n.at("velocity"), 2);
  EXPECT_EQ(n.at("trails"), 1);  // a track with a single position has no trail
  for (const Marker& m : a.markers) {
    if (m.ns == "clusters") {
      EXPECT_EQ(m.points.size(), 2u * 24u);  // 12 edges per box
      EXPECT_EQ(m.header.frame_id, "velodyne");
    }
    if (m.ns == "tracks") EXPECT_EQ(m.header.frame_id, "odom");
    if (m.ns == "track_ids" && m.id == 7) EXPECT_EQ(m.text, "7");
    EXPECT_NEAR(m.header.stamp.toSec(), 10.5, 1e-6);
  }
}

TEST(Markers, DetectionsAreColouredByTheirProbability) {
  const auto a = live::make_markers(frame_with_two_tracks());
  for (const Marker& m : a.markers) {
    if (m.ns != "detections" || m.points.empty()) continue;
    ASSERT_EQ(m.colors.size(), m.points.size());
    if (m.id == 1) EXPECT_GT(m.colors[0].r, m.colors[0].b);  // P = 0.9: red
    else EXPECT_LT(m.colors[0].r, m.colors[0].b);            // P = 0.1: blue
  }
}

TEST(Markers, PeoplePosesHoldOnlyPeopleHeadingAlongTheirVelocity) {
  auto f = frame_with_two_tracks();
  f.tracks[0].vx = 0.0;
  f.tracks[0].vy = 1.0;  // walking along +y: yaw 90 degrees
  const auto poses = live::make_people_poses(f);
  EXPECT_EQ(poses.header.frame_id, "odom");
  ASSERT_EQ(poses.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(poses.poses[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(poses.poses[0].position.y, 2.0);
  EXPECT_NEAR(2 * std::atan2(poses.poses[0].orientation.z, poses.poses[0].orientation.w), M_PI / 2, 1e-9);
}
