// sources.simulator as a stage: frames, aligned ground truth, end of stream, bad input.

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

std::string tiny(const std::string& extra = "") {
  return "type: sources.simulator\nparams: {scenario: " + std::string(PNLIDAR_SCENARIO_DIR) +
         "/tiny.yaml, frames: 3" + extra + "}\n";
}

TEST(SimulatorStage, EmitsCloudsWithAlignedGroundTruthThenEnds) {
  testing::StageHarness h(tiny());
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(h.run());
    auto cloud = h.output<PointCloud>("cloud");
    auto truth = h.output<GroundTruth>("truth");
    ASSERT_TRUE(cloud && truth);
    EXPECT_GT(cloud->points.size(), 1000u);
    EXPECT_EQ(truth->point_instance.size(), cloud->points.size());
    EXPECT_EQ(cloud->header.sequence, truth->header.sequence);
    EXPECT_EQ(cloud->header.sensor, "vlp16");
    EXPECT_FALSE(truth->objects.empty());
    for (const auto& p : cloud->points) ASSERT_LT(p.ring, 16);
    // Every point labelled with a person's id lies in that person's box.
    for (std::size_t k = 0; k < cloud->points.size(); ++k) {
      int id = truth->point_instance[k];
      if (id == 0) continue;
      for (const auto& o : truth->objects)
        if (o.id == id) {
          EXPECT_GE(cloud->points[k].x, o.box.min[0] - 1e-4f);
          EXPECT_LE(cloud->points[k].x, o.box.max[0] + 1e-4f);
        }
    }
  }
  EXPECT_FALSE(h.run());
}

TEST(SimulatorStage, IsDeterministicForAGivenSeed) {
  testing::StageHarness a(tiny(", seed: 3")), b(tiny(", seed: 3")), c(tiny(", seed: 4"));
  a.run(), b.run(), c.run();
  const auto& pa = a.output<PointCloud>("cloud")->points;
  const auto& pb = b.output<PointCloud>("cloud")->points;
  const auto& pc = c.output<PointCloud>("cloud")->points;
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(0, std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Point)));
  EXPECT_TRUE(pa.size() != pc.size() || std::memcmp(pa.data(), pc.data(), pa.size() * sizeof(Point)) != 0);
}

TEST(SimulatorStage, SwapsTheSensorByParameter) {
  testing::StageHarness h(tiny(", sensor: hdl64e"));
  ASSERT_TRUE(h.run());
  auto cloud = h.output<PointCloud>("cloud");
  EXPECT_EQ(cloud->header.sensor, "hdl64e");
  std::uint16_t max_ring = 0;
  for (const auto& p : cloud->points) max_ring = std::max(max_ring, p.ring);
  EXPECT_GT(max_ring, 40);  // 64 channels, not 16
  EXPECT_THROW(testing::StageHarness(tiny(", sensor: vlp17")), ConfigError);
}

TEST(SimulatorStage, NamesTheScenarioParameterWhenTheFileIsMissing) {
  try {
    testing::StageHarness h("type: sources.simulator\nparams: {scenario: /no/such/scenario.yaml}\n");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("<harness>:2:20: stage 'stage' (sources.simulator): open failed: params.scenario"),
              std::string::npos)
        << msg;
  }
}

}  // namespace
}  // namespace pnlidar
