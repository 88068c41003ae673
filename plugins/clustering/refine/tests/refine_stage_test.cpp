#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar {
namespace {

using ::testing::HasSubstr;

// Two people side by side, 0.6 m apart (front halves of 0.2 m cylinders, heads on top),
// as one cluster, the way a clusterer with a 0.5 m tolerance leaves them.
std::shared_ptr<PointCloud> two_people(std::uint32_t& first_of_second) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->has_ring = false;
  for (int person = 0; person < 2; ++person) {
    if (person == 1) first_of_second = std::uint32_t(cloud->points.size());
    const float cy = 0.6f * float(person), height = person ? 1.62f : 1.75f;
    for (float z = -0.78f; z <= -0.8f + height; z += 0.05f) {
      const float r = z > -0.8f + height - 0.25f ? 0.1f : 0.2f;
      for (float a = 1.6f; a < 4.7f; a += 0.03f / r)
        cloud->points.push_back({6 + r * std::cos(a), cy + r * std::sin(a), z, 10, 0, 0, 0});
    }
  }
  return cloud;
}

std::shared_ptr<ClusterList> one_cluster(const std::shared_ptr<const PointCloud>& cloud) {
  auto list = std::make_shared<ClusterList>();
  list->header.sequence = 7;
  list->cloud = cloud;
  std::vector<std::uint32_t> all(cloud->points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
  list->add(all);
  return list;
}

TEST(RefineStage, SplitsAMergedPairOverTheSameCloud) {
  std::uint32_t second = 0;
  const auto cloud = two_people(second);
  testing::StageHarness h("type: clustering.refine");
  h.push("clusters", one_cluster(cloud));
  h.run();
  const auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), cloud.get());
  EXPECT_EQ(out->header.sequence, 7u);
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->points_of(0).front(), 0u);
  EXPECT_EQ(out->points_of(1).front(), second);
  EXPECT_EQ(out->points_of(0).size(), second);
  EXPECT_LT(out->boxes[0].max[1], out->boxes[1].min[1]);
}

TEST(RefineStage, RulesCanBeSwitchedOff) {
  std::uint32_t second = 0;
  const auto cloud = two_people(second);
  testing::StageHarness h("type: clustering.refine\nparams: {split: false, join: false, ground_residue: off}");
  h.push("clusters", one_cluster(cloud));
  h.run();
  EXPECT_EQ(h.output<ClusterList>("clusters")->size(), 1u);
}

TEST(RefineStage, NonFinitePointsAreDroppedAndACloudWithoutClustersIsFine) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->points.push_back({std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, 0, 0, 0});
  cloud->points.push_back({3, 0, 0, 0, 0, 0, 0});
  testing::StageHarness h("type: clustering.refine");
  auto list = std::make_shared<ClusterList>();
  list->cloud = cloud;
  list->indices = {0, 1};
  list->offsets = {0, 1, 2};
  h.push("clusters", list);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_EQ(out->size(), 1u);
  EXPECT_EQ(out->points_of(0)[0], 1u);

  auto empty = std::make_shared<ClusterList>();
  empty->cloud = cloud;
  h.push("clusters", empty);
  h.run();
  EXPECT_EQ(h.output<ClusterList>("clusters")->size(), 0u);
}

TEST(RefineStage, ABrokenListIsAnErrorNamingTheProblem) {
  testing::StageHarness h("type: clustering.refine");
  auto no_cloud = std::make_shared<ClusterList>();
  h.push("clusters", no_cloud);
  try {
    h.run();
    FAIL() << "a list without a cloud was accepted";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("carries no cloud"));
  }
  auto cloud = std::make_shared<PointCloud>();
  cloud->points.push_back({3, 0, 0, 0, 0, 0, 0});
  auto out_of_range = std::make_shared<ClusterList>();
  out_of_range->cloud = cloud;
  out_of_range->indices = {5};
  out_of_range->offsets = {0, 1};
  h.push("clusters", out_of_range);
  EXPECT_THROW(h.run(), std::exception);
}

TEST(RefineStageParams, BadValuesAreConfigurationErrors) {
  auto errors = [](const std::string& params) {
    return testing::StageHarness::validate("type: clustering.refine\nparams: {" + params + "}").str();
  };
  EXPECT_THAT(errors("join_max_width: 1.2"), HasSubstr("params.join_max_width = 1.2; must not exceed split_min_width"));
  EXPECT_THAT(errors("head_min_height: 2.5"), HasSubstr("head_max_height"));
  EXPECT_THAT(errors("ground_residue: keep"), HasSubstr("must be one of: drop, split, off"));
  EXPECT_THAT(errors("cell_size: 0"), HasSubstr("params.cell_size = 0; must be > 0"));
  EXPECT_THAT(errors("cell_size: 0"), ::testing::Not(HasSubstr("parameter check failed")));
  EXPECT_TRUE(testing::StageHarness::validate("type: clustering.refine\nparams: {split: false, join_max_width: 1.2}").empty());
}

}  // namespace
}  // namespace pnlidar
