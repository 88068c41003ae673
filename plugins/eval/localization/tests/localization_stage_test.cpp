#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

void push_frame(testing::StageHarness& h, std::uint64_t sequence, Pose3 estimate, Pose3 truth, bool posed = true) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = sequence;
  cloud->header.sensor_pose = estimate;
  cloud->header.has_pose = posed;
  auto gt = std::make_shared<GroundTruth>();
  gt->header = cloud->header;
  gt->header.sensor_pose = truth;
  gt->header.has_pose = true;
  h.push("cloud", cloud);
  h.push("truth", gt);
  h.run();
}

TEST(LocalizationEval, ScoresTheCloudsPoseAgainstTheTruths) {
  testing::StageHarness h("type: eval.localization");
  push_frame(h, 0, {1.0, 2.0, 0.8, 0, 0, 0.10}, {1.0, 2.0, 0.8, 0, 0, 0.10});
  push_frame(h, 1, {1.3, 2.4, 0.8, 0, 0, 0.15}, {1.0, 2.0, 0.8, 0, 0, 0.10});  // 0.5 m, 0.05 rad off
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["kind"], "localization");
  EXPECT_EQ(m["frames"], 2);
  EXPECT_NEAR(m["mean_m"].get<double>(), 0.25, 1e-9);
  EXPECT_NEAR(m["max_m"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(m["last_m"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(m["max_yaw_rad"].get<double>(), 0.05, 1e-9);
}

TEST(LocalizationEval, ACloudWithoutAPoseFailsTheFrameNamingIt) {
  testing::StageHarness h("type: eval.localization");
  try {
    push_frame(h, 7, {}, {}, false);
    FAIL() << "a cloud without a pose was scored";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("frame 7: the cloud has no pose"), std::string::npos) << e.what();
  }
}

TEST(LocalizationEval, ANonFinitePoseFailsTheFrame) {
  testing::StageHarness h("type: eval.localization");
  try {
    push_frame(h, 3, {std::nan(""), 0, 0, 0, 0, 0}, {});
    FAIL() << "a NaN pose was scored";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3: the cloud's pose is not finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pnlidar
