// clustering.adaptive through the harness, both implementations.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

using ::testing::HasSubstr;

void add_point(PointCloud& c, float x, float y, float z) { c.points.push_back(Point{x, y, z, 0, 0, 0, 0}); }

// A person: an upright cylinder of points 5 cm apart, 0.25 m radius, centred `range` m
// ahead, from z = -0.7 to 0.7 (sensor frame).
void add_person(PointCloud& c, float range, float y = 0.0f) {
  for (int k = 0; k <= 28; ++k)
    for (int a = 0; a < 31; ++a) {
      const float t = 2.0f * 3.14159265f * float(a) / 31.0f;
      add_point(c, range + 0.25f * std::cos(t), y + 0.25f * std::sin(t), -0.7f + 0.05f * float(k));
    }
}

std::string yaml(const std::string& params) { return "type: clustering.adaptive\nparams: {" + params + "}\n"; }

std::shared_ptr<const ClusterList> run_once(testing::StageHarness& h, std::shared_ptr<PointCloud> cloud) {
  h.push("cloud", cloud);
  h.run();
  return h.output<ClusterList>("clusters");
}

class AdaptiveStage : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Implementations, AdaptiveStage, ::testing::Values("fast", "pcl"));

TEST_P(AdaptiveStage, PersonOnARingBorderIsSplitUnlessMerged) {
  // Ranges 4.65 .. 5.2 m: across the border R = 5 between rings (2, 5] and (5, 8].
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = 3;
  add_person(*cloud, 4.9f);
  testing::StageHarness split(yaml("implementation: " + GetParam()));
  auto out = run_once(split, cloud);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), cloud.get());
  EXPECT_EQ(out->header.sequence, 3u);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->indices.size(), cloud->points.size());
  // The inner piece ends at the border, the outer one reaches the person's far side.
  EXPECT_LE(std::min(out->boxes[0].max[0], out->boxes[1].max[0]), 5.0f);
  EXPECT_NEAR(std::max(out->boxes[0].max[0], out->boxes[1].max[0]), 5.15f, 1e-5);
  testing::StageHarness merged(yaml("merge_ring_borders: true, implementation: " + GetParam()));
  out = run_once(merged, cloud);
  ASSERT_EQ(out->size(), 1u);
  EXPECT_EQ(out->indices.size(), cloud->points.size());
  EXPECT_NEAR(out->boxes[0].min[0], 4.65f, 2e-3);
  EXPECT_NEAR(out->boxes[0].max[0], 5.15f, 1e-5);
}

TEST_P(AdaptiveStage, ToleranceGrowsWithRange) {
  // Two blocks 0.25 m apart: separate at 3 m (ring (2, 5], 0.2 m), one cluster at 6 m
  // (ring (5, 8], 0.3 m).
  auto blocks_at = [](float x) {
    auto c = std::make_shared<PointCloud>();
    for (float y0 : {0.0f, 0.35f})  // 0.1 m wide blocks, 0.25 m gap
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j)
          for (int k = 0; k < 3; ++k) add_point(*c, x + 0.05f * float(i), y0 + 0.1f * float(j), 0.05f * float(k));
    return c;
  };
  testing::StageHarness h(yaml("implementation: " + GetParam()));
  EXPECT_EQ(run_once(h, blocks_at(3.0f))->size(), 2u);
  EXPECT_EQ(run_once(h, blocks_at(6.0f))->size(), 1u);
}

TEST_P(AdaptiveStage, RangeModeAndMaxRange) {
  // A short pole at horizontal range 4.9 m, 1.2 .. 1.5 m up: its 3-D range is above 5 m.
  auto pole = std::make_shared<PointCloud>();
  for (int k = 0; k < 7; ++k) add_point(*pole, 4.9f, 0, 1.2f + 0.05f * float(k));
  for (int k = 0; k < 7; ++k) add_point(*pole, 39.0f, 0, 0.05f * float(k));  // last ring
  for (int k = 0; k < 7; ++k) add_point(*pole, 45.0f, 0, 0.05f * float(k));  // beyond 40 m
  testing::StageHarness d3(yaml("implementation: " + GetParam()));
  auto out = run_once(d3, pole);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_GT(out->boxes[0].min[2], 1.0f);
  testing::StageHarness far(yaml("max_range: 50, implementation: " + GetParam()));
  EXPECT_EQ(run_once(far, pole)->size(), 3u);
  testing::StageHarness near(yaml("max_range: 30, implementation: " + GetParam()));
  EXPECT_EQ(run_once(near, pole)->size(), 1u);  // last ring 28 m: 39 m is dropped too
  // In 2d mode the pole is in ring (2, 5] with tolerance 0.2; 0.05 m steps still join.
  testing::StageHarness d2(yaml("range_mode: 2d, implementation: " + GetParam()));
  EXPECT_EQ(run_once(d2, pole)->size(), 2u);
}

TEST_P(AdaptiveStage, EmptyAndTinyClouds) {
  testing::StageHarness h(yaml("min_points: 1, implementation: " + GetParam()));
  EXPECT_EQ(run_once(h, std::make_shared<PointCloud>())->size(), 0u);
  auto one = std::make_shared<PointCloud>();
  add_point(*one, 1, 1, 0);
  EXPECT_EQ(run_once(h, one)->size(), 1u);
  auto origin = std::make_shared<PointCloud>();
  add_point(*origin, 0, 0, 0);  // range 0 is in no ring
  EXPECT_EQ(run_once(h, origin)->size(), 0u);
}

TEST(AdaptiveStageParams, BadValuesAreConfigurationErrors) {
  auto errors = [](const std::string& params) { return testing::StageHarness::validate(yaml(params)).str(); };
  EXPECT_THAT(errors("vertical_resolution_deg: 0"), HasSubstr("params.vertical_resolution_deg = 0; must be in (0, 90)"));
  EXPECT_THAT(errors("vertical_resolution_deg: 90"), HasSubstr("must be in (0, 90)"));
  EXPECT_THAT(errors("delta_d: 0"), HasSubstr("params.delta_d = 0; must be > 0"));
  EXPECT_THAT(errors("max_range: 1.5"), HasSubstr("params.max_range = 1.5; the first ring's radius"));
  EXPECT_THAT(errors("range_mode: xy"), HasSubstr("must be one of: 3d, 2d"));
  EXPECT_THAT(errors("implementation: gpu"), HasSubstr("must be one of: fast, pcl"));
  EXPECT_THAT(errors("min_points: 50, max_points: 40"), HasSubstr("max_points must be >= min_points"));
  EXPECT_THAT(errors("delta_d: 0"), ::testing::Not(HasSubstr("parameter check failed")));
  EXPECT_TRUE(testing::StageHarness::validate(
                  yaml("vertical_resolution_deg: 0.4, max_range: 80, merge_ring_borders: true, implementation: pcl"))
                  .empty());
}

}  // namespace
}  // namespace pnlidar
