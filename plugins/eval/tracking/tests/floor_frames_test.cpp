#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/floor_frames.h"

namespace pnlidar::eval {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FloorFrames, PlacesASensorPointByTheSensorPose) {
  // Sensor at (2, 3) facing +y: its forward axis is the world's +y, its left the world's -x.
  SensorPose pose{2, 3, 0.8, 0, 0, kPi / 2};
  FloorPoint p = sensor_to_fixed(pose, {1.0f, 0.5f, -0.8f});
  EXPECT_NEAR(p.x, 2 - 0.5, 1e-6);
  EXPECT_NEAR(p.y, 3 + 1.0, 1e-6);
}

TEST(FloorFrames, RollAndPitchTiltTheSensorAxes) {
  // Pitched down by 90 degrees (positive pitch turns +x towards -z): the sensor's +z axis
  // points forward along the world's +x.
  SensorPose pitched{0, 0, 0, 0, kPi / 2, 0};
  FloorPoint p = sensor_to_fixed(pitched, {0.0f, 0.0f, 1.0f});
  EXPECT_NEAR(p.x, 1.0, 1e-6);
  EXPECT_NEAR(p.y, 0.0, 1e-6);
  // Rolled by 90 degrees: the sensor's +z axis points to the world's -y.
  SensorPose rolled{0, 0, 0, kPi / 2, 0, 0};
  p = sensor_to_fixed(rolled, {0.0f, 0.0f, 1.0f});
  EXPECT_NEAR(p.x, 0.0, 1e-6);
  EXPECT_NEAR(p.y, -1.0, 1e-6);
}

TEST(FloorFrames, MovesAWorldPointToWhereOdometryWouldSeeIt) {
  // Truly at (10, 0) facing +x, the robot believes it is at (10.5, 1) facing +y. A person 2 m
  // ahead of it, at world (12, 0), is 2 m ahead of the believed pose: (10.5, 3).
  SensorPose truth{10, 0, 0, 0, 0, 0}, odometry{10.5, 1, 0, 0, 0, kPi / 2};
  FloorPoint p = world_to_odometry(truth, odometry, {12, 0});
  EXPECT_NEAR(p.x, 10.5, 1e-9);
  EXPECT_NEAR(p.y, 3.0, 1e-9);
  // Without drift nothing moves.
  p = world_to_odometry(truth, truth, {12, 0});
  EXPECT_NEAR(p.x, 12.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}

TEST(FloorFrames, MappingAPlacedSensorPointEqualsPlacingItByOdometry) {
  SensorPose truth{4, -2, 0.8, 0, 0, 0.3}, odometry{4.2, -1.7, 0.8, 0, 0, 0.25};
  const std::array<float, 3> q{3.0f, -1.0f, -0.5f};
  FloorPoint via_world = world_to_odometry(truth, odometry, sensor_to_fixed(truth, q));
  FloorPoint direct = sensor_to_fixed(odometry, q);
  EXPECT_NEAR(via_world.x, direct.x, 1e-9);
  EXPECT_NEAR(via_world.y, direct.y, 1e-9);
}

}  // namespace
}  // namespace pnlidar::eval
