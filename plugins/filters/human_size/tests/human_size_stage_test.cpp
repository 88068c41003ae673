#include <gtest/gtest.h>

#include <string>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar {
namespace {

// Appends a w x d x h block of points (a 3 x 3 x 3 grid) with its corner at (x, y, z).
std::vector<std::uint32_t> block(PointCloud& cloud, float x, float y, float z, float w, float d, float h) {
  std::vector<std::uint32_t> members;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        members.push_back(std::uint32_t(cloud.points.size()));
        cloud.points.push_back({x + w * float(i) / 2, y + d * float(j) / 2, z + h * float(k) / 2, 1, 0, 0, 0});
      }
  return members;
}

struct Scene {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  std::vector<std::vector<std::uint32_t>> members;
  std::shared_ptr<ClusterList> list(bool with_boxes = true) const {
    auto l = std::make_shared<ClusterList>();
    l->header.sequence = 12;
    l->header.sensor = "vlp16";
    l->cloud = cloud;
    for (const auto& m : members) {
      if (with_boxes) {
        l->add(m);
      } else {
        l->indices.insert(l->indices.end(), m.begin(), m.end());
        l->offsets.push_back(std::uint32_t(l->indices.size()));
      }
    }
    return l;
  }
};

Scene scene() {
  Scene s;
  s.members.push_back(block(*s.cloud, 5, 0, -0.8f, 0.5f, 0.4f, 1.7f));   // 0 a person
  s.members.push_back(block(*s.cloud, 8, 2, -0.8f, 3.0f, 0.3f, 2.5f));   // 1 a wall piece: too wide, too tall
  s.members.push_back(block(*s.cloud, 2, -3, -0.8f, 0.1f, 0.1f, 1.0f));  // 2 a pole: too thin
  s.members.push_back(block(*s.cloud, 4, 4, 2.5f, 0.5f, 0.5f, 0.5f));    // 3 a lamp: its lowest point too high
  s.members.push_back(block(*s.cloud, 0, 6, 0.0f, 1.0f, 1.0f, 2.0f));    // 4 exactly the largest allowed
  return s;
}

TEST(HumanSizeStage, KeepsHumanSizedClustersOverTheSameCloud) {
  testing::StageHarness h("type: filters.human_size");
  const Scene s = scene();
  auto in = s.list();
  h.push("clusters", in);
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->cloud.get(), s.cloud.get());
  EXPECT_EQ(out->header.sequence, 12u);
  EXPECT_EQ(out->header.sensor, "vlp16");
  ASSERT_EQ(out->size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t from = k == 0 ? 0 : 4;
    EXPECT_EQ(std::vector<std::uint32_t>(out->points_of(k).begin(), out->points_of(k).end()), s.members[from]);
    EXPECT_EQ(out->boxes[k].min, in->boxes[from].min);
    EXPECT_EQ(out->boxes[k].max, in->boxes[from].max);
    EXPECT_EQ(out->centroids[k], in->centroids[from]);
  }
}

TEST(HumanSizeStage, LimitsAreParameters) {
  const Scene s = scene();
  auto kept = [&](const std::string& params) {
    testing::StageHarness h("type: filters.human_size\nparams: {" + params + "}");
    h.push("clusters", s.list());
    h.run();
    return h.output<ClusterList>("clusters")->size();
  };
  EXPECT_EQ(kept("width: [0.05, 4], depth: [0.05, 1], height: [0.2, 3]"), 4u);  // all but the lamp
  EXPECT_EQ(kept("width: [0.05, 4], depth: [0.05, 1], height: [0.2, 3], max_min_z: 3"), 5u);
  EXPECT_EQ(kept("height: [0.2, 1.99]"), 1u);  // the 2 m block goes
  EXPECT_EQ(kept("width: [0.6, 1.0]"), 1u);    // the person is 0.5 m along x
}

TEST(HumanSizeStage, BoxesMissingFromAHandBuiltListAreComputed) {
  testing::StageHarness h("type: filters.human_size");
  const Scene s = scene();
  h.push("clusters", s.list(false));
  h.run();
  auto out = h.output<ClusterList>("clusters");
  ASSERT_EQ(out->size(), 2u);
  EXPECT_EQ(out->boxes.size(), 2u);
  EXPECT_EQ(out->centroids.size(), 2u);
  EXPECT_FLOAT_EQ(out->boxes[0].max[2], 0.9f);
  // Without boxes and without a cloud there is nothing to measure: a clear error.
  auto orphan = s.list(false);
  orphan->cloud = nullptr;
  h.push("clusters", orphan);
  EXPECT_THROW(h.run(), std::exception);
}

TEST(HumanSizeStage, AMalformedListIsAnErrorNotACrash) {
  testing::StageHarness h("type: filters.human_size");
  const Scene s = scene();
  auto bad = s.list();
  bad->offsets.clear();  // size() would be -1
  h.push("clusters", bad);
  EXPECT_THROW(h.run(), std::exception);
  auto short_offsets = s.list();
  short_offsets->offsets.back() = std::uint32_t(short_offsets->indices.size() + 10);
  h.push("clusters", short_offsets);
  EXPECT_THROW(h.run(), std::exception);
}

TEST(HumanSizeStage, AnEmptyListGivesAnEmptyList) {
  testing::StageHarness h("type: filters.human_size");
  auto in = std::make_shared<ClusterList>();
  h.push("clusters", in);
  ASSERT_NO_THROW(h.run());
  EXPECT_EQ(h.output<ClusterList>("clusters")->size(), 0u);
}

TEST(HumanSizeStage, ParameterErrorsAreCaughtBeforeRunning) {
  auto problems = [](const std::string& params) {
    return testing::StageHarness::validate("type: filters.human_size\nparams: {" + params + "}").str();
  };
  EXPECT_EQ(problems(""), "");
  EXPECT_EQ(problems("width: [0.2, 1.0], depth: [0.2, 1.0], height: [0.5, 2.0], max_min_z: 2.0"), "");
  EXPECT_NE(problems("width: [0.2]").find("width"), std::string::npos);
  EXPECT_NE(problems("depth: [0.2, 1.0, 2.0]").find("depth"), std::string::npos);
  EXPECT_NE(problems("height: [2.0, 0.2]").find("height"), std::string::npos);
  EXPECT_NE(problems("width: [-0.1, 1.0]").find("width"), std::string::npos);
  EXPECT_NE(problems("width: 0.5").find("width"), std::string::npos);
  EXPECT_NE(problems("cluster_min_z: 2.0").find("cluster_min_z"), std::string::npos);
}

}  // namespace
}  // namespace pnlidar
