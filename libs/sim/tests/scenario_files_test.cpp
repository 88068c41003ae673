// The scenario files shipped in pipelines/scenarios describe what their comments promise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

double distance_from_sensor(const Frame& frame, const ObjectTruth& object) {
  return std::hypot(object.position.x - frame.true_pose.x, object.position.y - frame.true_pose.y);
}

TEST(ScenarioFiles, TwoPeopleCrossingIsThePapersTable4Setting) {
  Simulator simulator(testing::load_named("two_people_crossing.yaml"), 1);
  ASSERT_EQ(simulator.frame_count(), 172u);
  Frame first;
  Frame last;
  simulator.render(0, first);
  simulator.render(171, last);
  ASSERT_EQ(first.objects.size(), 2u);
  const ObjectTruth& approaching_start = first.objects[0];
  const ObjectTruth& approaching_end = last.objects[0];
  EXPECT_NEAR(distance_from_sensor(first, approaching_start), 25.0, 0.1);
  EXPECT_NEAR(distance_from_sensor(last, approaching_end), 1.0, 0.1);
  // Even at 25 m the VLP-16 puts a few points on a person (the paper's Fig. 10 shows 5).
  EXPECT_GE(approaching_start.num_points, 3u);
  EXPECT_GT(approaching_end.num_points, 100u);
  // The other one crosses at 19 m first and at 11 m later.
  EXPECT_NEAR(first.objects[1].position.x, 19.0, 1e-9);
  EXPECT_NEAR(last.objects[1].position.x, 11.0, 1e-9);
  // Person 1's distance shrinks every frame.
  Frame frame;
  double previous = 1e9;
  for (std::size_t k = 0; k < simulator.frame_count(); k += 10) {
    simulator.render(k, frame);
    const double distance = distance_from_sensor(frame, frame.objects[0]);
    EXPECT_LT(distance, previous);
    previous = distance;
  }
}

TEST(ScenarioFiles, AtriumIsCrowdedAtAllRangesAndNeverEmpties) {
  Simulator simulator(testing::load_named("atrium_stationary.yaml"), 1);
  EXPECT_EQ(simulator.frame_count(), 12000u);
  EXPECT_GE(simulator.people().size(), 40u);
  Frame frame;
  for (std::size_t k : {0u, 6000u, 11999u}) {
    simulator.render(k, frame);
    int seen = 0;
    int far = 0;
    double nearest = 1e9;
    for (const ObjectTruth& object : frame.objects) {
      if (object.object_class != ObjectClass::pedestrian || object.num_points == 0) continue;
      ++seen;
      const double distance = distance_from_sensor(frame, object);
      far += distance > 25.0;
      nearest = std::min(nearest, distance);
    }
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_GE(seen, 20);
    EXPECT_LE(seen, 45);
    EXPECT_GE(far, 1);
    EXPECT_LT(nearest, 6.0);
  }
  // Someone comes within a metre of the robot for a minute.
  simulator.render(900, frame);
  bool close = false;
  for (const ObjectTruth& object : frame.objects) {
    close |= object.num_points > 0 && distance_from_sensor(frame, object) < 1.0;
  }
  EXPECT_TRUE(close);
}

TEST(ScenarioFiles, MovingRobotDrivesAtWalkingPaceWithBoundedOdometryNoise) {
  Simulator simulator(testing::load_named("atrium_moving.yaml"), 3);
  const Pose start = simulator.true_pose(0);
  const Pose odom_start = simulator.odom_pose(0);
  EXPECT_EQ(start.x, odom_start.x);
  EXPECT_EQ(start.yaw, odom_start.yaw);
  EXPECT_DOUBLE_EQ(start.z, 0.8);
  const OdometryNoise noise = simulator.scenario().robot.odometry;
  double largest_error = 0.0;
  int straight_steps = 0;
  for (std::size_t k = 1; k < 1000; ++k) {
    const Pose a = simulator.true_pose(k - 1);
    const Pose b = simulator.true_pose(k);
    const Pose oa = simulator.odom_pose(k - 1);
    const Pose ob = simulator.odom_pose(k);
    const double step = std::hypot(b.x - a.x, b.y - a.y);
    // 0.6 m/s along the path; the chord is shorter where the path turns a corner.
    ASSERT_LE(step * simulator.rate_hz(), 0.6 + 1e-9);
    straight_steps += std::abs(step * simulator.rate_hz() - 0.6) < 1e-6;
    const double odom_step = std::hypot(ob.x - oa.x, ob.y - oa.y);
    // Each increment is off by at most 6 sigma of its own noise.
    ASSERT_LT(std::abs(odom_step - step), 6.0 * noise.translation_per_m * std::sqrt(step) + 1e-12);
    const double turn = std::abs(std::remainder(b.yaw - a.yaw, 2 * std::numbers::pi));
    const double odom_turn = std::remainder(ob.yaw - oa.yaw, 2 * std::numbers::pi);
    const double turn_sigma = noise.rotation_per_rad * std::sqrt(turn) + noise.rotation_per_m * std::sqrt(step);
    ASSERT_LT(std::abs(std::abs(odom_turn) - turn), 6.0 * turn_sigma + 1e-12);
    largest_error = std::max(largest_error, std::hypot(ob.x - b.x, ob.y - b.y));
  }
  EXPECT_GT(straight_steps, 900);
  // After 100 s (60 m) the dead-reckoned pose has drifted, but not absurdly.
  EXPECT_GT(largest_error, 0.01);
  EXPECT_LT(largest_error, 5.0);

  // Points stay in the sensor frame: the floor is at z = -0.8 wherever the robot is.
  Frame frame;
  simulator.render(500, frame);
  int floor_points = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    if (frame.point_class[i] != static_cast<std::uint8_t>(PointClass::floor)) continue;
    ++floor_points;
    ASSERT_NEAR(frame.points[i].z, -0.8, 0.03);
  }
  EXPECT_GT(floor_points, 5000);
  EXPECT_NE(frame.true_pose.x, frame.odom_pose.x);
}

}  // namespace
}  // namespace pnlidar::sim
