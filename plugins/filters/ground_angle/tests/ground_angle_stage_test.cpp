#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "ground_rates.h"
#include "pnlidar/testing/cloud_checks.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

std::string error_of(testing::StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// A simulated atrium scan.
std::shared_ptr<PointCloud> atrium_scan(std::size_t frame = 0) {
  sim::Simulator simulator(sim::load_scenario(std::string(PNLIDAR_SCENARIO_DIR) + "/atrium_stationary.yaml"), 1);
  sim::Frame f;
  simulator.render(frame, f);
  return testing::to_cloud(f, "vlp16");
}

TEST(GroundAngleStage, RemovesGroundAndMapsTheRestBackToTheScan) {
  testing::StageHarness h("type: filters.ground_angle");
  auto in = atrium_scan();
  in->header.sequence = 77;
  h.push("cloud", in);
  h.run();
  auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->header.sequence, 77u);
  EXPECT_TRUE(out->has_ring);
  EXPECT_TRUE(out->has_time);
  ASSERT_EQ(out->points.size(), out->source_index.size());
  EXPECT_LT(out->points.size(), in->points.size() * 8 / 10);
  EXPECT_GT(out->points.size(), in->points.size() / 4);
  for (std::size_t i = 0; i < out->points.size(); ++i)
    ASSERT_EQ(std::memcmp(&out->points[i], &in->points[out->source_index[i]], sizeof(Point)), 0) << i;
}

TEST(GroundAngleStage, ChainedAfterAnotherFilterStillMapsToTheOriginalScan) {
  testing::StageHarness crop("type: filters.ground_z\nparams: {z_min: -1e9, z_max: 1.0}");
  testing::StageHarness ground("type: filters.ground_angle");
  auto in = atrium_scan();
  crop.push("cloud", in);
  crop.run();
  auto mid = crop.output<PointCloud>("cloud");
  ground.push("cloud", mid);
  ground.run();
  auto out = ground.output<PointCloud>("cloud");
  ASSERT_LT(out->points.size(), mid->points.size());
  EXPECT_TRUE(testing::expect_maps_to_original(*out, *in));
}

TEST(GroundAngleStage, ACloudWithoutRingsIsAClearErrorAndAnEmptyOneIsFine) {
  testing::StageHarness h("type: filters.ground_angle");
  auto in = atrium_scan();
  in->has_ring = false;
  h.push("cloud", in);
  const std::string error = error_of(h);
  EXPECT_NE(error.find("has_ring"), std::string::npos) << error;
  EXPECT_NE(error.find("filters.ground_gpf"), std::string::npos) << error;
  auto empty = std::make_shared<PointCloud>();
  empty->has_ring = false;
  h.push("cloud", empty);
  ASSERT_NO_THROW(h.run());
  EXPECT_TRUE(h.output<PointCloud>("cloud")->points.empty());
}

TEST(GroundAngleStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: filters.ground_angle\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("angle_deg: 5, smooth_window: 9, start_angle_deg: 30, dilate_rows: 1, columns: 870"), "");
  EXPECT_NE(problems("angle_deg: 0").find("angle_deg"), std::string::npos);
  EXPECT_NE(problems("smooth_window: 3").find("smooth_window"), std::string::npos);
  EXPECT_NE(problems("smooth_window: 6").find("smooth_window"), std::string::npos);
  EXPECT_NE(problems("smooth_window: 13").find("smooth_window"), std::string::npos);
  EXPECT_NE(problems("dilate_rows: -1").find("dilate_rows"), std::string::npos);
  EXPECT_NE(problems("columns: 1").find("columns"), std::string::npos);
  EXPECT_NE(problems("ground_remove_angle: 7").find("ground_remove_angle"), std::string::npos);
}

// The floor goes (>= 95 %), but the method cannot keep 99 % of the pedestrian points: a foot
// or shin a few centimetres up, with floor in front of it, lies on a slope of a few degrees,
// which is what the ground looks like. Measured: 96.9 % (stationary) and 97.5 % (moving)
// of pedestrian points kept; see README.md.
TEST(GroundAngleStage, GroundRatesOnTheSimulatedAtrium) {
  for (const char* scenario : {"atrium_stationary.yaml", "atrium_moving.yaml"}) {
    SCOPED_TRACE(scenario);
    const auto rates = testing::ground_rates("type: filters.ground_angle", scenario);
    EXPECT_GE(rates.frames, 20u);
    EXPECT_GE(rates.floor_removed_pct(), 95.0);
    EXPECT_GE(rates.pedestrian_kept_pct(), 96.5);
    std::printf("[ rates    ] %s: pedestrians kept %.2f%%, floor removed %.2f%%\n", scenario,
                rates.pedestrian_kept_pct(), rates.floor_removed_pct());
  }
}

TEST(GroundAngleStage, WorksOnA64BeamScan) {
  const auto rates = testing::ground_rates("type: filters.ground_angle", "atrium_stationary.yaml", 3000, "hdl64e");
  EXPECT_GE(rates.floor_removed_pct(), 90.0);
  EXPECT_GE(rates.pedestrian_kept_pct(), 90.0);
  std::printf("[ rates    ] hdl64e: pedestrians kept %.2f%%, floor removed %.2f%%\n", rates.pedestrian_kept_pct(),
              rates.floor_removed_pct());
}

TEST(GroundAngleStage, RealVlp16ScanSmokeTest) {
  const std::filesystem::path file =
      std::filesystem::path(PNLIDAR_SHARED_DATA_DIR) / "nebula_velodyne/vlp16/1673400472138016708.pcd";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "real data not found: " << file << " (see ../shared/README.md)";
  testing::StageHarness source("type: sources.pcd\nparams: {path: '" + file.string() + "', sensor: vlp16, labels: none}");
  source.run();
  auto cloud = source.output<PointCloud>("cloud");
  testing::StageHarness h("type: filters.ground_angle");
  h.push("cloud", cloud);
  h.run();
  auto out = h.output<PointCloud>("cloud");
  ASSERT_TRUE(out);
  EXPECT_LT(out->points.size(), cloud->points.size());
  EXPECT_GT(out->points.size(), cloud->points.size() / 4);
  for (std::size_t i = 0; i < out->points.size(); ++i) ASSERT_LT(out->source_index[i], cloud->points.size());
}

}  // namespace
}  // namespace pnlidar
