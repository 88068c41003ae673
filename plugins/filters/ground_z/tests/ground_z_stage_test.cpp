#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "ground_rates.h"
#include "pnlidar/testing/cloud_checks.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

std::shared_ptr<PointCloud> column_of_heights() {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = 3;
  cloud->header.sensor = "vlp16";
  cloud->has_time = true;
  for (int i = 0; i < 40; ++i)
    cloud->points.push_back({2.0f, 0.1f * float(i), -1.0f + 0.1f * float(i), float(i), 0.001f * float(i), std::uint16_t(i % 16), 0});
  return cloud;
}

TEST(GroundZStage, KeepsTheBandAndMapsEveryPointBackToTheScan) {
  testing::StageHarness h("type: filters.ground_z\nparams: {z_min: -0.5, z_max: 1.0}");
  auto in = column_of_heights();
  h.push("cloud", in);
  h.run();
  auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->header.sequence, 3u);
  EXPECT_EQ(out->header.sensor, "vlp16");
  EXPECT_TRUE(out->has_ring);
  EXPECT_TRUE(out->has_time);
  ASSERT_EQ(out->points.size(), out->source_index.size());
  for (std::size_t i = 0; i < out->points.size(); ++i) {
    const Point& p = out->points[i];
    const Point& q = in->points[out->source_index[i]];
    EXPECT_EQ(std::memcmp(&p, &q, sizeof(Point)), 0) << i;
    EXPECT_GE(p.z, -0.5f);
    EXPECT_LE(p.z, 1.0f);
  }
  // z = -1.0 + 0.1 i is in [-0.5, 1.0] for i = 5..20 (float rounding at the ends aside).
  EXPECT_GE(out->points.size(), 14u);
  EXPECT_LE(out->points.size(), 16u);
}

TEST(GroundZStage, ChainedFiltersStillMapToTheOriginalScan) {
  testing::StageHarness first("type: filters.ground_z\nparams: {z_min: -0.5}");
  testing::StageHarness second("type: filters.ground_z\nparams: {z_min: -1e9, z_max: 1.0}");
  auto in = column_of_heights();
  first.push("cloud", in);
  first.run();
  auto mid = first.output<PointCloud>("cloud");
  second.push("cloud", mid);
  second.run();
  auto out = second.output<PointCloud>("cloud");
  ASSERT_LT(out->points.size(), mid->points.size());
  ASSERT_LT(mid->points.size(), in->points.size());
  EXPECT_TRUE(testing::expect_maps_to_original(*out, *in));
  EXPECT_EQ(out->original_index(0), 5u);
}

TEST(GroundZStage, EmptyAndRinglessCloudsPassThrough) {
  testing::StageHarness h("type: filters.ground_z");
  auto empty = std::make_shared<PointCloud>();
  h.push("cloud", empty);
  ASSERT_NO_THROW(h.run());
  EXPECT_TRUE(h.output<PointCloud>("cloud")->points.empty());
  auto ringless = column_of_heights();
  ringless->has_ring = false;
  h.push("cloud", ringless);
  ASSERT_NO_THROW(h.run());
  EXPECT_FALSE(h.output<PointCloud>("cloud")->has_ring);
  EXPECT_EQ(h.output<PointCloud>("cloud")->points.size(), 38u);  // z >= -0.8: i >= 2
}

TEST(GroundZStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: filters.ground_z\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("z_min: -0.8, z_max: 1.2"), "");
  EXPECT_NE(problems("z_min: 1.0, z_max: 0.0").find("z_min"), std::string::npos);
  EXPECT_NE(problems("z_min: low").find("z_min"), std::string::npos);
  EXPECT_NE(problems("zmin: -0.8").find("zmin"), std::string::npos);
}

// The paper's setting, z >= -0.8 with the sensor 0.8 m up, keeps every pedestrian point but
// only the floor returns that noise puts below -0.8: about half. A band 2 cm above the floor
// does what ground removal should.
TEST(GroundZStage, GroundRatesOnTheSimulatedAtrium) {
  for (const char* scenario : {"atrium_stationary.yaml", "atrium_moving.yaml"}) {
    SCOPED_TRACE(scenario);
    const auto tight = testing::ground_rates("type: filters.ground_z\nparams: {z_min: -0.78}", scenario);
    EXPECT_GE(tight.frames, 20u);
    EXPECT_GE(tight.pedestrian_kept_pct(), 99.0);
    EXPECT_GE(tight.floor_removed_pct(), 95.0);
    const auto paper = testing::ground_rates("type: filters.ground_z", scenario);
    EXPECT_GE(paper.pedestrian_kept_pct(), 99.9);
    EXPECT_GT(paper.floor_removed_pct(), 40.0);
    EXPECT_LT(paper.floor_removed_pct(), 60.0);
    std::printf("[ rates    ] %s: z_min -0.78: pedestrians kept %.2f%%, floor removed %.2f%%; z_min -0.8: %.2f%%, %.2f%%\n",
                scenario, tight.pedestrian_kept_pct(), tight.floor_removed_pct(), paper.pedestrian_kept_pct(),
                paper.floor_removed_pct());
  }
}

}  // namespace
}  // namespace pnlidar
