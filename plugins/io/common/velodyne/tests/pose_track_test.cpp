#include <cmath>

#include <gtest/gtest.h>

#include "pnlidar/velodyne/pose_track.hpp"

namespace pnlidar::velodyne {
namespace {

TimedPose at_x(double t, double x) {
  TimedPose p;
  p.stamp = t;
  p.x = x;
  return p;
}

TEST(PoseTrack, NearestAndLatestBefore) {
  PoseTrack nearest(PoseTrack::Match::Nearest, 0.5), before(PoseTrack::Match::Before, 0.5);
  for (PoseTrack* t : {&nearest, &before}) {
    t->add(at_x(1.0, 1.0));
    t->add(at_x(1.2, 2.0));
    t->add(at_x(1.1, 1.5));  // out of order
  }
  EXPECT_EQ(nearest.at(1.19)->x, 2.0);
  EXPECT_EQ(before.at(1.19)->x, 1.5);
  EXPECT_EQ(before.at(1.1)->x, 1.5);
  EXPECT_EQ(nearest.at(0.9)->x, 1.0);
  EXPECT_FALSE(before.at(0.9));  // nothing before
  EXPECT_EQ(before.at(1.6)->x, 2.0);
  EXPECT_FALSE(nearest.at(1.8));  // beyond the tolerance
  EXPECT_FALSE(nearest.settled(1.3, 1.3));
  EXPECT_TRUE(nearest.settled(1.2, 1.2));
  EXPECT_TRUE(nearest.settled(1.3, 1.81));
  nearest.forget_before(1.8);
  EXPECT_EQ(nearest.at(1.6)->x, 2.0);
}

TEST(PoseTrack, MountedOffsetTurnsWithTheRobot) {
  TimedPose base = at_x(0, 1.0);
  base.yaw = 3.14159265358979 / 2;
  TimedPose s = mounted(base, 0.5, 0.0, 0.8);
  EXPECT_NEAR(s.x, 1.0, 1e-12);
  EXPECT_NEAR(s.y, 0.5, 1e-12);
  EXPECT_NEAR(s.z, 0.8, 1e-12);
}

}  // namespace
}  // namespace pnlidar::velodyne
