#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "ground_rates.h"  // to_cloud
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

std::shared_ptr<PointCloud> posed_cloud(const sim::Frame& frame, const sim::Pose& pose) {
  auto cloud = testing::to_cloud(frame, "vlp16");
  cloud->header.has_pose = true;
  cloud->header.sensor_pose = Pose3{pose.x, pose.y, pose.z, 0.1, -0.2, pose.yaw};
  return cloud;
}

// The robot of atrium_moving drives its 52 m loop once (90 s), with its noisy odometry.
TEST(ScanMatchStage, KeepsTheMovingRobotsPoseCloserToTheTruthThanItsOdometry) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_moving.yaml");
  sim::Simulator simulator(std::move(scenario), 7);
  testing::StageHarness h("type: localization.scan_match");
  sim::Frame frame;
  double worst_match = 0, worst_odometry = 0, sum_match = 0, sum_odometry = 0;
  std::size_t frames = 0;
  for (std::size_t k = 0; k < 900; k += 3, ++frames) {
    simulator.render(k, frame);
    const auto in = posed_cloud(frame, frame.odom_pose);
    h.push("cloud", in);
    h.run();
    const auto out = h.output<PointCloud>("cloud");
    ASSERT_TRUE(out);
    ASSERT_EQ(out->points.size(), in->points.size());
    ASSERT_EQ(std::memcmp(out->points.data(), in->points.data(), in->points.size() * sizeof(Point)), 0);
    EXPECT_TRUE(out->header.has_pose);
    EXPECT_EQ(out->header.sequence, in->header.sequence);
    EXPECT_DOUBLE_EQ(out->header.sensor_pose.roll, 0.1);  // kept as it came
    EXPECT_DOUBLE_EQ(out->header.sensor_pose.pitch, -0.2);
    const sim::Pose& t = frame.true_pose;
    const double match = std::hypot(out->header.sensor_pose.x - t.x, out->header.sensor_pose.y - t.y);
    const double odometry = std::hypot(frame.odom_pose.x - t.x, frame.odom_pose.y - t.y);
    worst_match = std::max(worst_match, match), worst_odometry = std::max(worst_odometry, odometry);
    sum_match += match, sum_odometry += odometry;
  }
  std::printf("[ pose     ] %zu scans: mean error %.3f m matched, %.3f m odometry; worst %.3f m, %.3f m\n", frames,
              sum_match / double(frames), sum_odometry / double(frames), worst_match, worst_odometry);
  EXPECT_LT(worst_match, 0.1);
  EXPECT_LT(sum_match, sum_odometry);
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m.at("scans").get<std::size_t>(), frames);
  EXPECT_GE(m.at("matched").get<std::size_t>(), frames * 9 / 10);
  EXPECT_GT(m.at("map_points").get<std::size_t>(), 1000u);
}

TEST(ScanMatchStage, AScanWithoutOdometryGetsAPose) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_moving.yaml");
  sim::Simulator simulator(std::move(scenario), 1);
  testing::StageHarness h("type: localization.scan_match");
  sim::Frame frame;
  // From frame 5, once the robot has turned onto the loop's first side: 3 m straight ahead.
  for (std::size_t k = 5; k <= 55; k += 5) {
    simulator.render(k, frame);
    auto in = testing::to_cloud(frame, "vlp16");
    h.push("cloud", in);
    h.run();
  }
  const auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out->header.has_pose);
  // The map is anchored at the first scan's pose (the identity): the motion since then.
  const sim::Pose first = simulator.true_pose(5), last = frame.true_pose;
  EXPECT_NEAR(std::hypot(out->header.sensor_pose.x, out->header.sensor_pose.y),
              std::hypot(last.x - first.x, last.y - first.y), 0.05);
  EXPECT_EQ(h.metrics()["stage"]["matched"], 10);
}

TEST(ScanMatchStage, RefusesANonFiniteOdometryPoseNamingTheFrame) {
  testing::StageHarness h("type: localization.scan_match");
  auto in = std::make_shared<PointCloud>();
  in->header.sequence = 12;
  in->header.has_pose = true;
  in->header.sensor_pose.x = std::nan("");
  h.push("cloud", in);
  try {
    h.run();
    FAIL() << "a NaN pose was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("frame 12: the odometry pose is not finite"), std::string::npos) << e.what();
  }
}

TEST(ScanMatchStage, AnEmptyCloudKeepsThePrediction) {
  testing::StageHarness h("type: localization.scan_match");
  auto in = std::make_shared<PointCloud>();
  in->header.has_pose = true;
  in->header.sensor_pose.x = 2.5;
  h.push("cloud", in);
  h.run();
  EXPECT_DOUBLE_EQ(h.output<PointCloud>("cloud")->header.sensor_pose.x, 2.5);
  EXPECT_TRUE(h.output<PointCloud>("cloud")->points.empty());
}

TEST(ScanMatchStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: localization.scan_match\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_NE(problems("min_z: 3, max_z: 2").find("params.min_z = 3; must be below max_z"), std::string::npos);
  EXPECT_NE(problems("min_range: 50").find("min_range"), std::string::npos);
  EXPECT_NE(problems("cell: 0").find("cell"), std::string::npos);
  EXPECT_NE(problems("inlier_distance: 0.6").find("must be > 0 and at most max_correspondence"), std::string::npos);
  EXPECT_NE(problems("min_inlier_share: 2").find("min_inlier_share"), std::string::npos);
  EXPECT_NE(problems("max_iterations: 0").find("max_iterations"), std::string::npos);
}

}  // namespace
}  // namespace pnlidar
