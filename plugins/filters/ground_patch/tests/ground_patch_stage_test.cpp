#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "ground_rates.h"
#include "pnlidar/testing/cloud_checks.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

TEST(GroundPatchStage, SplitsTheScanAndMapsBothPartsBackToIt) {
  testing::StageHarness h("type: filters.ground_patch");
  auto in = testing::floor_and_pole(12, 0.25f, 0.01f);
  h.push("cloud", in);
  h.run();
  auto kept = h.output<PointCloud>("cloud");
  auto ground = h.output<PointCloud>("ground");
  ASSERT_TRUE(kept && ground);
  EXPECT_EQ(kept->header.sequence, 9u);
  EXPECT_EQ(kept->points.size() + ground->points.size(), in->points.size());
  ASSERT_EQ(kept->points.size(), kept->source_index.size());
  // The whole pole stays (it starts 10 cm above the floor), and only the pole.
  std::size_t pole = 0;
  for (std::size_t i = 0; i < kept->points.size(); ++i) {
    EXPECT_EQ(std::memcmp(&kept->points[i], &in->points[kept->source_index[i]], sizeof(Point)), 0);
    pole += kept->points[i].intensity == 2.0f;
  }
  std::size_t pole_in = 0;
  for (const Point& p : in->points) pole_in += p.intensity == 2.0f;
  EXPECT_GE(pole_in, 34u);
  EXPECT_EQ(pole, pole_in);
  // and the floor points closer than zone_edges[0] = 0.5 m, which no bin judges
  EXPECT_LE(kept->points.size(), pole + 20);
  for (std::size_t i = 0; i < ground->points.size(); ++i) {
    EXPECT_EQ(ground->points[i].intensity, 1.0f);
    EXPECT_EQ(std::memcmp(&ground->points[i], &in->points[ground->source_index[i]], sizeof(Point)), 0);
  }
}

TEST(GroundPatchStage, ChainedAfterAnotherFilterStillMapsToTheOriginalScan) {
  testing::StageHarness crop("type: filters.ground_z\nparams: {z_min: -1e9, z_max: 0.5}");
  testing::StageHarness patch("type: filters.ground_patch");
  auto in = testing::floor_and_pole(12, 0.25f, 0.01f);
  crop.push("cloud", in);
  crop.run();
  patch.push("cloud", crop.output<PointCloud>("cloud"));
  patch.run();
  auto out = patch.output<PointCloud>("cloud");
  ASSERT_GT(out->points.size(), 10u);
  EXPECT_TRUE(testing::expect_maps_to_original(*out, *in));
  for (const Point& p : out->points) EXPECT_LE(p.z, 0.5f);
}

TEST(GroundPatchStage, EmptySinglePointRinglessAndNonFiniteClouds) {
  testing::StageHarness h("type: filters.ground_patch");
  h.push("cloud", std::make_shared<PointCloud>());
  ASSERT_NO_THROW(h.run());
  EXPECT_TRUE(h.output<PointCloud>("cloud")->points.empty());
  EXPECT_TRUE(h.output<PointCloud>("ground")->points.empty());

  auto one = std::make_shared<PointCloud>();
  one->points.push_back({2, 0, -0.8f, 1, 0, 0, 0});
  h.push("cloud", one);
  ASSERT_NO_THROW(h.run());
  EXPECT_EQ(h.output<PointCloud>("cloud")->points.size(), 1u);  // one point fixes no plane: kept

  auto ringless = testing::floor_and_pole(12, 0.25f, 0.01f);
  ringless->has_ring = false;  // rings are not used
  h.push("cloud", ringless);
  ASSERT_NO_THROW(h.run());
  EXPECT_FALSE(h.output<PointCloud>("cloud")->has_ring);
  EXPECT_GE(h.output<PointCloud>("cloud")->points.size(), 35u);

  // Non-finite points go to neither output; the others keep their original indices.
  auto dirty = testing::floor_and_pole(12, 0.25f, 0.01f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  dirty->points[0].x = nan;
  dirty->points[5].z = -inf;
  dirty->points.push_back({inf, 0, 0, 0, 0, 0, 0});
  h.push("cloud", dirty);
  ASSERT_NO_THROW(h.run());
  auto kept = h.output<PointCloud>("cloud");
  auto ground = h.output<PointCloud>("ground");
  EXPECT_EQ(kept->points.size() + ground->points.size(), dirty->points.size() - 3);
  for (const auto* out : {kept.get(), ground.get()})
    for (std::uint32_t index : out->source_index) {
      EXPECT_NE(index, 0u);
      EXPECT_NE(index, 5u);
      EXPECT_NE(index, dirty->points.size() - 1);
    }
}

TEST(GroundPatchStage, ParameterErrorsNameTheParameter) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: filters.ground_patch\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("zone_edges: [1, 5, 12, 30, 100], zone_rings: [1, 2, 3, 4], zone_sectors: [8, 16, 32, 64], "
                     "distance_threshold: 0.2, sensor_height: 1.73"),
            "");
  EXPECT_NE(problems("zone_edges: [0.5, 4, 3, 25, 80]").find("zone_edges"), std::string::npos);
  EXPECT_NE(problems("zone_edges: [0.5, 4, 10, 25]").find("zone_edges"), std::string::npos);
  EXPECT_NE(problems("zone_rings: [2, 0, 4, 4]").find("zone_rings"), std::string::npos);
  EXPECT_NE(problems("zone_sectors: [16, 32, 5400, 32]").find("zone_sectors"), std::string::npos);
  EXPECT_NE(problems("min_band: 0.3").find("min_band"), std::string::npos);
  EXPECT_NE(problems("distance_threshold: 0").find("distance_threshold"), std::string::npos);
  EXPECT_NE(problems("uprightness: 1.5").find("uprightness"), std::string::npos);
  EXPECT_NE(problems("sensor_height: -1").find("sensor_height"), std::string::npos);
  EXPECT_NE(problems("th_dist: 0.1").find("th_dist"), std::string::npos);
}

// On the simulated halls (flat floor, 1 cm noise, sensor 0.8 m up, nothing told about it):
// the floor goes and the pedestrians stay, whatever the distance threshold in 5-20 cm.
TEST(GroundPatchStage, GroundRatesOnTheSimulatedScenesAcrossThresholds) {
  for (const char* scenario : {"two_people_crossing.yaml", "atrium_stationary.yaml", "atrium_moving.yaml"}) {
    for (double th : {0.05, 0.125, 0.2}) {
      SCOPED_TRACE(std::string(scenario) + " distance_threshold " + std::to_string(th));
      const auto rates = testing::ground_rates(
          "type: filters.ground_patch\nparams: {distance_threshold: " + std::to_string(th) + "}", scenario,
          std::string(scenario).rfind("two", 0) == 0 ? 20 : 300);
      std::printf("[ rates    ] %s th %.3f: pedestrians kept %.2f%%, floor removed %.2f%%\n", scenario, th,
                  rates.pedestrian_kept_pct(), rates.floor_removed_pct());
      EXPECT_GE(rates.frames, 8u);
      EXPECT_GE(rates.floor_removed_pct(), 97.0);
      EXPECT_GE(rates.pedestrian_kept_pct(), 97.0);
    }
  }
}

TEST(GroundPatchStage, RemovesTheFloorOfA64BeamScan) {
  const auto rates = testing::ground_rates("type: filters.ground_patch", "atrium_stationary.yaml", 3000, "hdl64e");
  std::printf("[ rates    ] hdl64e: pedestrians kept %.2f%%, floor removed %.2f%%\n", rates.pedestrian_kept_pct(),
              rates.floor_removed_pct());
  EXPECT_GE(rates.floor_removed_pct(), 97.0);
  EXPECT_GE(rates.pedestrian_kept_pct(), 95.0);
}

}  // namespace
}  // namespace pnlidar
