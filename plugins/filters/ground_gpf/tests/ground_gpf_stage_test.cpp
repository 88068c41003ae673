#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "ground_rates.h"
#include "pnlidar/testing/cloud_checks.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

TEST(GroundGpfStage, RemovesTheFloorAndMapsTheRestBackToTheScan) {
  testing::StageHarness h("type: filters.ground_gpf");
  auto in = testing::floor_and_pole(8, 0.5f);
  h.push("cloud", in);
  h.run();
  auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->header.sequence, 9u);
  ASSERT_EQ(out->points.size(), out->source_index.size());
  // The pole above Th_dist = 0.2 m stays: z from -0.6 up, 33 points or so.
  EXPECT_GE(out->points.size(), 30u);
  for (std::size_t i = 0; i < out->points.size(); ++i) {
    EXPECT_EQ(out->points[i].intensity, 2.0f);
    EXPECT_GT(out->points[i].z, -0.61f);
    EXPECT_EQ(std::memcmp(&out->points[i], &in->points[out->source_index[i]], sizeof(Point)), 0);
  }
}

TEST(GroundGpfStage, ChainedAfterAnotherFilterStillMapsToTheOriginalScan) {
  testing::StageHarness crop("type: filters.ground_z\nparams: {z_min: -1e9, z_max: 0.5}");
  testing::StageHarness gpf("type: filters.ground_gpf");
  auto in = testing::floor_and_pole(8, 0.5f);
  crop.push("cloud", in);
  crop.run();
  auto mid = crop.output<PointCloud>("cloud");
  gpf.push("cloud", mid);
  gpf.run();
  auto out = gpf.output<PointCloud>("cloud");
  ASSERT_GT(out->points.size(), 10u);
  ASSERT_LT(out->points.size(), 30u);  // the pole below 0.5 m
  EXPECT_TRUE(testing::expect_maps_to_original(*out, *in));
  for (const Point& p : out->points) EXPECT_LE(p.z, 0.5f);
}

TEST(GroundGpfStage, EmptyAndRinglessCloudsAreFine) {
  testing::StageHarness h("type: filters.ground_gpf");
  h.push("cloud", std::make_shared<PointCloud>());
  ASSERT_NO_THROW(h.run());
  EXPECT_TRUE(h.output<PointCloud>("cloud")->points.empty());
  auto ringless = testing::floor_and_pole(8, 0.5f);
  ringless->has_ring = false;  // GPF does not use rings
  h.push("cloud", ringless);
  ASSERT_NO_THROW(h.run());
  EXPECT_FALSE(h.output<PointCloud>("cloud")->has_ring);
  EXPECT_GE(h.output<PointCloud>("cloud")->points.size(), 30u);
}

TEST(GroundGpfStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: filters.ground_gpf\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("segments: 1, iterations: 3, lpr_points: 20, seed_threshold: 1.2, distance_threshold: 0.3, sensor_height: 2.5"), "");
  EXPECT_NE(problems("segments: 0").find("segments"), std::string::npos);
  EXPECT_NE(problems("iterations: 0").find("iterations"), std::string::npos);
  EXPECT_NE(problems("lpr_points: 0").find("lpr_points"), std::string::npos);
  EXPECT_NE(problems("distance_threshold: 0").find("distance_threshold"), std::string::npos);
  EXPECT_NE(problems("seed_threshold: -0.1").find("seed_threshold"), std::string::npos);
  EXPECT_NE(problems("sensor_height: 0").find("sensor_height"), std::string::npos);
  EXPECT_NE(problems("num_seg: 3").find("num_seg"), std::string::npos);
}

// With the paper's Th_dist = 0.2 m the floor goes, and so does everything within 20 cm of it:
// the feet and lower legs, some 7 % of a pedestrian's points. A 2.5 cm band (the simulated
// floor is flat, with 1 cm of noise) meets the 99 % / 95 % goal.
TEST(GroundGpfStage, GroundRatesOnTheSimulatedAtrium) {
  for (const char* scenario : {"atrium_stationary.yaml", "atrium_moving.yaml"}) {
    SCOPED_TRACE(scenario);
    const auto tight = testing::ground_rates("type: filters.ground_gpf\nparams: {distance_threshold: 0.025}", scenario);
    EXPECT_GE(tight.frames, 20u);
    EXPECT_GE(tight.pedestrian_kept_pct(), 99.0);
    EXPECT_GE(tight.floor_removed_pct(), 95.0);
    const auto paper = testing::ground_rates("type: filters.ground_gpf", scenario);
    EXPECT_GE(paper.floor_removed_pct(), 99.0);
    EXPECT_GE(paper.pedestrian_kept_pct(), 90.0);
    EXPECT_LT(paper.pedestrian_kept_pct(), 96.0);
    std::printf("[ rates    ] %s: Th_dist 0.025: pedestrians kept %.2f%%, floor removed %.2f%%; Th_dist 0.2: %.2f%%, %.2f%%\n",
                scenario, tight.pedestrian_kept_pct(), tight.floor_removed_pct(), paper.pedestrian_kept_pct(),
                paper.floor_removed_pct());
  }
}

TEST(GroundGpfStage, RemovesTheFloorOfA64BeamScan) {
  const auto rates = testing::ground_rates("type: filters.ground_gpf", "atrium_stationary.yaml", 3000, "hdl64e");
  EXPECT_GE(rates.floor_removed_pct(), 99.0);
  EXPECT_GE(rates.pedestrian_kept_pct(), 80.0);  // its dense low rings put more points on the legs
}

TEST(GroundGpfStage, RealVlp16ScanSmokeTest) {
  const std::filesystem::path file =
      std::filesystem::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "real data not found: " << file << " (see ../shared/README.md)";
  testing::StageHarness source("type: sources.pcd\nparams: {path: '" + file.string() + "', sensor: vlp16, labels: none}");
  source.run();
  auto cloud = source.output<PointCloud>("cloud");
  testing::StageHarness h("type: filters.ground_gpf");
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out);
  // Something is ground, and not everything.
  EXPECT_LT(out->points.size(), cloud->points.size());
  EXPECT_GT(out->points.size(), cloud->points.size() / 4);
  for (std::size_t i = 0; i < out->points.size(); ++i) ASSERT_LT(out->source_index[i], cloud->points.size());
}

}  // namespace
}  // namespace pnlidar
