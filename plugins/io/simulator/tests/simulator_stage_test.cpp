// sources.simulator as a stage: frames, aligned ground truth, end of stream, bad input.

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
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

// `scenario: tiny` names a shipped scenario, as `pnlidar simulate tiny` does; a name with no
// such file or shipped scenario is refused at validation with the shipped ones listed.
TEST(SimulatorStage, TakesAShippedScenarioByName) {
  testing::StageHarness by_name("type: sources.simulator\nparams: {scenario: tiny, frames: 3, seed: 3}\n");
  testing::StageHarness by_path(tiny(", seed: 3"));
  ASSERT_TRUE(by_name.run());
  ASSERT_TRUE(by_path.run());
  EXPECT_EQ(by_name.output<PointCloud>("cloud")->points.size(), by_path.output<PointCloud>("cloud")->points.size());
  const std::string msg = testing::StageHarness::validate("type: sources.simulator\nparams: {scenario: tinny}\n").str();
  EXPECT_NE(msg.find("params.scenario = tinny; no file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'tiny'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find("atrium_stationary"), std::string::npos) << msg;
}

std::string with_segments(const std::string& segments, const std::string& extra = "") {
  return "type: sources.simulator\nparams: {scenario: " + std::string(PNLIDAR_SCENARIO_DIR) +
         "/tiny.yaml, segments: " + segments + extra + "}\n";
}

std::vector<std::uint64_t> sequences(testing::StageHarness& h) {
  std::vector<std::uint64_t> out;
  for (const auto& truth : h.run_to_end<GroundTruth>("truth", 100)) out.push_back(truth->header.sequence);
  return out;
}

TEST(SimulatorStage, RendersEachSegmentInTurnKeepingTheScenarioFrameIndex) {
  testing::StageHarness h(with_segments("[[2, 3, 2], [10, 2, 1]]"));
  EXPECT_EQ(sequences(h), (std::vector<std::uint64_t>{2, 4, 6, 10, 11}));
  h.reset();  // back to the first segment
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.output<PointCloud>("cloud")->header.sequence, 2u);
}

TEST(SimulatorStage, ASegmentFrameIsTheSameScanAsWhenRenderedAlone) {
  testing::StageHarness segmented(with_segments("[[1, 2, 3]]", ", seed: 5"));
  testing::StageHarness alone("type: sources.simulator\nparams: {scenario: " + std::string(PNLIDAR_SCENARIO_DIR) +
                              "/tiny.yaml, first_frame: 4, frames: 1, seed: 5}\n");
  ASSERT_TRUE(segmented.run() && segmented.run());  // frames 1 and 4
  ASSERT_TRUE(alone.run());
  const auto& a = segmented.output<PointCloud>("cloud")->points;
  const auto& b = alone.output<PointCloud>("cloud")->points;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Point)));
}

TEST(SimulatorStage, ExpectsAsManyFramesAsTheSegmentsHold) {
  StageRegistry registry;
  ValidatedPipeline vp = load_pipeline_text(
      "schema: pnlidar.pipeline/v1\nname: t\nstages:\n  - name: source\n    type: sources.simulator\n"
      "    params: {scenario: " + std::string(PNLIDAR_SCENARIO_DIR) + "/tiny.yaml, segments: [[0, 4, 1], [12, 3, 3]]}\n",
      "t.yaml", {}, registry);
  std::vector<std::uint64_t> expected;
  ExecutorOptions options;
  options.on_frame = [&](const Progress& p) { expected.push_back(p.expected); };
  Executor ex(std::move(vp), options);
  RunReport r = ex.run();
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.frames, 7u);
  ASSERT_EQ(expected.size(), 7u);
  EXPECT_EQ(expected.front(), 7u);
}

std::string problems(const std::string& segments, const std::string& extra = "") {
  return testing::StageHarness::validate(with_segments(segments, extra)).str();
}

TEST(SimulatorStage, RefusesSegmentsThatOverlapGoBackwardsOrAreEmpty) {
  EXPECT_EQ(problems("[[0, 5, 1], [5, 2, 2]]"), "");
  std::string overlap = problems("[[0, 5, 1], [4, 2, 1]]");
  EXPECT_NE(overlap.find("segment 1 = [4, 2, 1] starts at frame 4, not after the last frame (4) of segment 0"),
            std::string::npos) << overlap;
  EXPECT_NE(problems("[[10, 2, 1], [3, 2, 1]]").find("segment 1 = [3, 2, 1]"), std::string::npos);
  // Interleaved strides overlap too: segment 1 would start inside segment 0's span.
  EXPECT_NE(problems("[[0, 3, 4], [2, 2, 4]]").find("segment 1"), std::string::npos);
  EXPECT_NE(problems("[[0, 0, 1]]").find("segment 0 = [0, 0, 1]: count must be at least 1"), std::string::npos);
  EXPECT_NE(problems("[[0, 2, 0]]").find("segment 0 = [0, 2, 0]: stride must be at least 1"), std::string::npos);
  EXPECT_NE(problems("[[0, 2]]").find("segment 0 has 2 numbers; each is [first, count, stride]"), std::string::npos);
  EXPECT_NE(problems("[[0, -2, 1]]").find("params.segments"), std::string::npos);
  EXPECT_NE(problems("[[0, 2, 1]]", ", frames: 3").find("either segments or first_frame/frames"), std::string::npos);
}

TEST(SimulatorStage, NamesTheSegmentThatRunsPastTheScenario) {
  try {
    testing::StageHarness h(with_segments("[[0, 2, 1], [15, 3, 3]]"));  // 15, 18, 21 of 20 frames
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("segment 1 = [15, 3, 3] ends at frame 21, but the scenario has only 20 frames"),
              std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace pnlidar
