// clustering.euclidean through the harness, both implementations.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Two 3 x 3 x 3 blocks of points 0.1 m apart, the second starting `gap` beyond the first.
std::shared_ptr<PointCloud> two_blocks(float gap, std::uint64_t sequence = 7) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->header.sequence = sequence;
  cloud->header.sensor = "vlp16";
  for (float x0 : {0.0f, 0.2f + gap})
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          cloud->points.push_back(Point{x0 + 0.1f * float(i), 1.0f + 0.1f * float(j), 0.1f * float(k), 10, 0, 0, 0});
  for (std::uint32_t i = 0; i < cloud->points.size(); ++i) cloud->source_index.push_back(1000 + 2 * i);
  return cloud;
}

std::string yaml(const std::string& params) { return "type: clustering.euclidean\nparams: {" + params + "}\n"; }

std::shared_ptr<const ClusterList> run_once(testing::StageHarness& h, std::shared_ptr<PointCloud> cloud) {
  h.push("cloud", cloud);
  h.run();
  return h.output<ClusterList>("clusters");
}

class EuclideanStage : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Implementations, EuclideanStage, ::testing::Values("fast", "pcl"));

TEST_P(EuclideanStage, ClustersCarryTheCloudHeaderBoxesAndCentroids) {
  testing::StageHarness h(yaml("tolerance: 0.5, implementation: " + GetParam()));
  auto cloud = two_blocks(0.6f);
  auto out = run_once(h, cloud);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), cloud.get());  // the input itself, not a copy
  EXPECT_EQ(out->header.sequence, 7u);
  EXPECT_EQ(out->header.sensor, "vlp16");
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->points_of(0).size(), 27u);
  EXPECT_EQ(out->points_of(0).front(), 0u);  // canonical: by smallest index, members ascending
  EXPECT_EQ(out->points_of(1).front(), 27u);
  EXPECT_TRUE(std::is_sorted(out->points_of(1).begin(), out->points_of(1).end()));
  EXPECT_FLOAT_EQ(out->boxes[1].min[0], 0.8f);
  EXPECT_FLOAT_EQ(out->boxes[1].max[2], 0.2f);
  EXPECT_NEAR(out->centroids[0][0], 0.1f, 1e-6);
  EXPECT_NEAR(out->centroids[0][1], 1.1f, 1e-6);
  // Cluster indices address the clustered cloud; its source_index leads back to the scan.
  EXPECT_EQ(out->cloud->original_index(out->points_of(1)[0]), 1054u);
}

TEST_P(EuclideanStage, ToleranceIsStrict) {
  testing::StageHarness h(yaml("tolerance: 0.5, implementation: " + GetParam()));
  EXPECT_EQ(run_once(h, two_blocks(0.49f))->size(), 1u);
  EXPECT_EQ(run_once(h, two_blocks(0.51f))->size(), 2u);
  EXPECT_EQ(run_once(h, two_blocks(0.5f))->size(), 2u);  // exactly at the tolerance: apart
}

TEST_P(EuclideanStage, SizeLimitsEmptyCloudAndOnePoint) {
  testing::StageHarness h(yaml("min_points: 28, implementation: " + GetParam()));
  EXPECT_EQ(run_once(h, two_blocks(0.6f))->size(), 0u);
  EXPECT_EQ(run_once(h, two_blocks(0.3f))->size(), 1u);  // 54 points together
  auto empty = std::make_shared<PointCloud>();
  auto out = run_once(h, empty);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->size(), 0u);
  EXPECT_EQ(out->cloud.get(), empty.get());

  testing::StageHarness single(yaml("min_points: 1, implementation: " + GetParam()));
  auto one = std::make_shared<PointCloud>();
  one->points.push_back(Point{3, 4, 5, 0, 0, 0, 0});
  out = run_once(single, one);
  ASSERT_EQ(out->size(), 1u);
  EXPECT_THAT(std::vector<std::uint32_t>(out->points_of(0).begin(), out->points_of(0).end()), ElementsAre(0u));

  testing::StageHarness capped(yaml("max_points: 27, implementation: " + GetParam()));
  EXPECT_EQ(run_once(capped, two_blocks(0.6f))->size(), 2u);
  EXPECT_EQ(run_once(capped, two_blocks(0.3f))->size(), 0u);
}

TEST(EuclideanStageParams, BadValuesAreConfigurationErrors) {
  auto errors = [](const std::string& params) { return testing::StageHarness::validate(yaml(params)).str(); };
  EXPECT_THAT(errors("tolerance: 0"), HasSubstr("params.tolerance = 0; must be > 0"));
  EXPECT_THAT(errors("tolerance: -1"), HasSubstr("must be > 0"));
  EXPECT_THAT(errors("min_points: 0"), HasSubstr("params.min_points = 0; must be >= 1"));
  EXPECT_THAT(errors("implementation: kdtree"), HasSubstr("must be one of: fast, pcl"));
  EXPECT_THAT(errors("min_points: 10, max_points: 9"), HasSubstr("max_points must be >= min_points"));
  EXPECT_THAT(errors("tolerence: 0.3"), HasSubstr("did you mean 'tolerance'"));
  // A failed parameter is reported once, without knock-on errors from the cross-checks.
  EXPECT_THAT(errors("min_points: 0"), ::testing::Not(HasSubstr("parameter check failed")));
  EXPECT_TRUE(testing::StageHarness::validate(yaml("tolerance: 0.3, implementation: pcl")).empty());
  EXPECT_THROW(testing::StageHarness(yaml("tolerance: 0")), std::exception);
}

}  // namespace
}  // namespace pnlidar
