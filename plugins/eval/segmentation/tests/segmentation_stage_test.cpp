#include <gtest/gtest.h>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar {
namespace {

// Two people: A (id 1, points 0-3) at 4 m and B (id 2, points 4-7) at 12 m; 3 more points
// of background. The clusterer saw the scan without its last point (source_index skips it).
struct Scene {
  std::shared_ptr<PointCloud> scan = std::make_shared<PointCloud>();
  std::shared_ptr<GroundTruth> truth = std::make_shared<GroundTruth>();
  Scene() {
    for (int i = 0; i < 4; ++i) scan->points.push_back({4.0f, 0.1f * i, 0.0f, 1, 0, 0, 0});
    for (int i = 0; i < 4; ++i) scan->points.push_back({12.0f, 0.1f * i, 0.0f, 1, 0, 0, 0});
    scan->points.push_back({30, 0, 0, 1, 0, 0, 0});
    scan->points.push_back({31, 0, 0, 1, 0, 0, 0});
    scan->points.push_back({32, 0, 0, 1, 0, 0, 0});
    truth->point_instance = {1, 1, 1, 1, 2, 2, 2, 2, 0, 0, 0};
    ObjectTruth a, b;
    a.id = 1, a.cls = "pedestrian", a.centroid = {4, 0.15f, 0}, a.box = {{3.9f, -0.1f, -0.1f}, {4.1f, 0.4f, 0.1f}};
    b.id = 2, b.cls = "pedestrian", b.centroid = {12, 0.15f, 0}, b.box = {{11.9f, -0.1f, -0.1f}, {12.1f, 0.4f, 0.1f}};
    truth->objects = {a, b};
  }
  // Clusters over the scan minus its last point, given as indices into that subset.
  std::shared_ptr<ClusterList> clusters(const std::vector<std::vector<std::uint32_t>>& groups) const {
    auto sub = std::make_shared<PointCloud>();
    for (std::uint32_t i = 0; i < 10; ++i) sub->points.push_back(scan->points[i]), sub->source_index.push_back(i);
    auto list = std::make_shared<ClusterList>();
    list->cloud = sub;
    for (const auto& g : groups) list->add(g);
    return list;
  }
};

nlohmann::json score(const Scene& s, std::shared_ptr<ClusterList> clusters, bool with_ids = true) {
  testing::StageHarness h("type: eval.segmentation");
  auto truth = std::make_shared<GroundTruth>(*s.truth);
  if (!with_ids) truth->point_instance.clear();
  h.push("clusters", clusters);
  h.push("truth", truth);
  h.push("scan", s.scan);
  h.run();
  return h.metrics()["stage"];
}

TEST(SegmentationEvaluator, ScoresEachPersonThroughTheSourceIndex) {
  Scene s;
  // A alone; B merged with two background points (6 > 1.3 * 4).
  auto m = score(s, s.clusters({{0, 1, 2, 3}, {4, 5, 6, 7, 8, 9}}));
  EXPECT_EQ(m["kind"], "segmentation");
  EXPECT_EQ(m["humans"], 2);
  EXPECT_EQ(m["correct"], 1);
  EXPECT_EQ(m["under_segmented"], 1);
  EXPECT_DOUBLE_EQ(m["precision"].get<double>(), 0.5);
  EXPECT_EQ(m["bands"]["0-10"]["correct"], 1);
  EXPECT_EQ(m["bands"]["10-20"]["under_segmented"], 1);
}

TEST(SegmentationEvaluator, TakesPeoplesPointsFromTheirBoxesWhenTheTruthHasNoIds) {
  Scene s;
  auto m = score(s, s.clusters({{0, 1}, {2, 3}, {4, 5, 6, 7}}), /*with_ids=*/false);
  EXPECT_EQ(m["over_segmented"], 1);
  EXPECT_EQ(m["correct"], 1);
}

TEST(SegmentationEvaluator, RefusesClustersFromAnotherScan) {
  Scene s;
  auto other = std::make_shared<PointCloud>();
  other->points.resize(50);
  auto list = std::make_shared<ClusterList>();
  list->cloud = other;
  list->add(std::vector<std::uint32_t>{40, 41});
  testing::StageHarness h("type: eval.segmentation");
  h.push("clusters", list);
  h.push("truth", s.truth);
  EXPECT_THROW(h.run(), RuntimeError);
}

}  // namespace
}  // namespace pnlidar
