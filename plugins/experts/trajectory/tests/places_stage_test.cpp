// experts.still_places: negatives from places seen unchanged, without tracks.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "stage_test_support.h"

namespace pnlidar {
namespace {

using namespace trajectory_testing;

// Three clusters a frame, 0.1 s apart: a still object (cluster 0, classified human), a walker
// at 1 m/s (cluster 1, human) and a still object classified not human (cluster 2).
Frame scene(std::uint64_t k) {
  Frame f = frame(k, 3, {0, 1});
  auto list = std::make_shared<ClusterList>(*f.detections->clusters);
  const float x = 0.1f * float(k);
  list->boxes[0] = {{5, 5, -0.8f}, {5.4f, 5.4f, 0.2f}};
  list->boxes[1] = {{x, -3, -0.8f}, {x + 0.5f, -2.5f, 0.9f}};
  list->boxes[2] = {{-4, 2, -0.8f}, {-3.5f, 2.6f, 0.0f}};
  f.detections->clusters = list;
  return f;
}

Collected run(testing::StageHarness& h, std::uint64_t from, std::uint64_t to) {
  Collected c;
  for (std::uint64_t k = from; k < to; ++k)
    if (auto b = feed(h, scene(k), false)) c.batches.push_back(b);
  return c;
}

TEST(StillPlacesStage, GivesNegativesOfAStillObjectOnceASecondAfterTheMinimumTime) {
  // 0.95 s rather than 1: the stamps are multiples of 0.1 s in floating point.
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 2, min_sample_interval: 0.95"));
  const Collected early = run(h, 0, 20);
  EXPECT_EQ(early.rows(), 0u) << "seen for less than 2 s";
  const Collected c = run(h, 20, 61);  // 2.0 s to 6.0 s
  ASSERT_EQ(c.rows(), 5u);             // at 2, 3, 4, 5 and 6 s
  std::int64_t place = -1;
  for (const auto& o : c.origins()) {
    EXPECT_EQ(o.cluster, 0) << "neither the walker nor the object classified not human";
    EXPECT_EQ(o.expert, "places");
    EXPECT_GE(o.evidence, 2.0f);
    if (place < 0) place = o.track;
    EXPECT_EQ(o.track, place) << "the sample's track is its place";
  }
  EXPECT_EQ(c.origins().front().sequence, 20u);
  for (const auto& b : c.batches) {
    EXPECT_EQ(b->negatives(), b->rows());
    EXPECT_EQ(b->row(0)[1], float(100 * b->header.sequence)) << "the row of cluster 0 of that frame";
  }
  const nlohmann::json m = h.metrics()["expert"];
  EXPECT_EQ(m["samples"], 5);
  EXPECT_EQ(m["places_giving_samples"], 1);
  EXPECT_GT(m["spaced_out"].get<int>(), 0);
}

TEST(StillPlacesStage, WithoutRequireHumanTakesEveryStillClusterAndCapsEachPlace) {
  testing::StageHarness h(
      stage("experts.still_places", "min_still_time: 2, require_human: false, min_sample_interval: 0, max_place_samples: 3"));
  const Collected c = run(h, 0, 40);
  ASSERT_EQ(c.rows(), 6u);  // three from each still object
  std::set<std::int32_t> clusters;
  for (const auto& o : c.origins()) clusters.insert(o.cluster);
  EXPECT_EQ(clusters, (std::set<std::int32_t>{0, 2}));
  EXPECT_GT(h.metrics()["expert"]["capped"].get<int>(), 0);
}

TEST(StillPlacesStage, EveryCorrectionGivesAFalsePositiveAtEveryScanAndSpacesOutTheRest) {
  // From 2.0 s to 3.9 s: the object classified human (cluster 0) at each of the 20 scans; the one
  // classified not human (cluster 2) once a second, at 2 and 3 s.
  testing::StageHarness h(stage("experts.still_places",
                                "min_still_time: 2, require_human: false, min_sample_interval: 0.95, "
                                "every_correction: true"));
  const Collected c = run(h, 0, 40);
  std::size_t of_human = 0, of_other = 0;
  for (const auto& o : c.origins()) (o.cluster == 0 ? of_human : of_other)++;
  EXPECT_EQ(of_human, 20u);
  EXPECT_EQ(of_other, 2u);
  EXPECT_EQ(h.metrics()["expert"]["corrections"], 20);
}

TEST(StillPlacesStage, AgreementHoldsBackWhatTheModelIsSureIsAPerson) {
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 2, max_probability: 0.8"));
  EXPECT_EQ(run(h, 0, 40).rows(), 0u);  // cluster 0 has P(human) = 0.9
  EXPECT_GT(h.metrics()["expert"]["contradicted"].get<int>(), 0);
}

// Three seconds of the scene with the sensor driving along x at `speed`; the still object
// stays at world x 5 to 5.4, so its box in the sensor frame moves back.
Collected drive_along_x(testing::StageHarness& h, double speed) {
  Collected c;
  for (std::uint64_t k = 0; k < 30; ++k) {
    Frame f = scene(k);
    const double sx = speed * 0.1 * double(k);
    f.detections->header.has_pose = true;
    f.detections->header.sensor_pose.x = sx;
    auto list = std::make_shared<ClusterList>(*f.detections->clusters);
    list->boxes[0].min[0] = float(5 - sx), list->boxes[0].max[0] = float(5.4 - sx);
    f.detections->clusters = list;
    if (auto b = feed(h, f, false)) c.batches.push_back(b);
  }
  return c;
}

TEST(StillPlacesStage, UsesTheSensorPoseSoAMovingSensorSeesAStillObjectStill) {
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 2"));
  EXPECT_EQ(drive_along_x(h, 0.5).rows(), 1u);  // at 2.0 s
}

// At 2 m/s the object's bearing turns from 45 to 96 degrees in 3 s: with sectors, no bearing
// has seen it for the minimum time.
TEST(StillPlacesStage, ViewSectorsTakeTheBearingFromTheSensorPose) {
  testing::StageHarness without(stage("experts.still_places", "min_still_time: 2"));
  EXPECT_EQ(drive_along_x(without, 2.0).rows(), 1u);
  testing::StageHarness with(stage("experts.still_places", "min_still_time: 2, view_sector: 15"));
  EXPECT_EQ(drive_along_x(with, 2.0).rows(), 0u) << "seen from each bearing for less than 2 s";
}

TEST(StillPlacesStage, NonFiniteBoxesGiveNothingAndABadFrameIsNamed) {
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 0"));
  Frame f = scene(0);
  auto list = std::make_shared<ClusterList>(*f.detections->clusters);
  list->boxes[0].min[0] = std::numeric_limits<float>::quiet_NaN();
  f.detections->clusters = list;
  const auto b = feed(h, f, false);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->rows(), 1u);  // the walker, human and "still" at once with no minimum time
  EXPECT_EQ(b->origins[0].cluster, 1);
  EXPECT_EQ(h.metrics()["expert"]["skipped_views"], 1);

  testing::StageHarness g(stage("experts.still_places"));
  Frame bad = scene(7);
  bad.detections->features = nullptr;
  try {
    feed(g, bad, false);
    FAIL() << "a frame without features was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("frame 7"), std::string::npos) << e.what();
  }
}

// A still object that the detections' segmentation cuts in three at every scan, with both
// borders of the middle piece moving (as a refinement's cuts move with a driving sensor's view),
// and a second segmentation that keeps it whole. Points 0-9 are the object, 10-11 a stray return.
// Only the middle piece is classified human.
struct CutObject {
  std::shared_ptr<const PointCloud> cloud = std::make_shared<PointCloud>();
  Frame frame(std::uint64_t k) const {
    Frame f = trajectory_testing::frame(k, 4, {1});
    auto pieces = std::make_shared<ClusterList>();
    pieces->header = f.detections->header;
    pieces->cloud = cloud;
    const std::uint32_t ia = 2 + std::uint32_t(k % 3), ib = 6 + std::uint32_t((k + 1) % 3);
    const float a = 5.2f + 0.1f * float(k % 3), b = 5.6f + 0.1f * float((k + 1) % 3);
    std::vector<std::uint32_t> left, middle, right;
    for (std::uint32_t i = 0; i < 10; ++i) (i < ia ? left : i < ib ? middle : right).push_back(i);
    add(*pieces, left, {{5, 5, -0.8f}, {a, 5.4f, 0.9f}});
    add(*pieces, middle, {{a, 5, -0.8f}, {b, 5.4f, 0.9f}});
    add(*pieces, right, {{b, 5, -0.8f}, {6, 5.4f, 0.9f}});
    add(*pieces, {10, 11}, {{-3, -3, -0.8f}, {-2.8f, -2.8f, 0.0f}});  // on no place
    f.detections->clusters = pieces;
    return f;
  }
  std::shared_ptr<ClusterList> whole(std::uint64_t k) const {
    auto w = std::make_shared<ClusterList>();
    w->header.sequence = k, w->header.stamp = double(k) * kDt;
    w->cloud = cloud;
    std::vector<std::uint32_t> all(10);
    for (std::uint32_t i = 0; i < 10; ++i) all[i] = i;
    add(*w, all, {{5, 5, -0.8f}, {6, 5.4f, 0.9f}});
    return w;
  }
  static void add(ClusterList& list, const std::vector<std::uint32_t>& members, Box3 box) {
    list.indices.insert(list.indices.end(), members.begin(), members.end());
    list.offsets.push_back(std::uint32_t(list.indices.size()));
    list.boxes.push_back(box);
    list.centroids.push_back({0, 0, 0});
  }
};

std::size_t rows_cut_object(bool with_places, std::set<std::int32_t>* clusters = nullptr,
                            nlohmann::json* metrics = nullptr) {
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 2, min_sample_interval: 0"));
  const CutObject object;
  std::size_t rows = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    if (with_places) h.push("places", object.whole(k));
    h.push("detections", object.frame(k).detections);
    h.run();
    if (auto b = h.output<SampleBatch>("samples")) {
      rows += b->rows();
      if (clusters)
        for (const auto& o : b->origins) clusters->insert(o.cluster);
    }
  }
  if (metrics) *metrics = h.metrics()["expert"];
  return rows;
}

TEST(StillPlacesStage, PlacesFromAnotherSegmentationKeepAnObjectCutAnewAtEveryScan) {
  EXPECT_EQ(rows_cut_object(false), 0u) << "the middle piece's footprint moves: never a still place";
  std::set<std::int32_t> clusters;
  nlohmann::json m;
  // From 2.0 s to 3.9 s: the middle piece, on the whole object's still place, at each of the 20 scans.
  EXPECT_EQ(rows_cut_object(true, &clusters, &m), 20u);
  EXPECT_EQ(clusters, (std::set<std::int32_t>{1}));
  EXPECT_EQ(m["unplaced"], 40) << "the stray return, at every scan";
  EXPECT_EQ(m["places_giving_samples"], 1);
}

TEST(StillPlacesStage, PlacesOfAnotherFrameOrCloudAreNamedErrors) {
  const CutObject object;
  auto expect_error = [&](std::shared_ptr<ClusterList> places, const std::string& message) {
    testing::StageHarness h(stage("experts.still_places"));
    h.push("places", places);
    h.push("detections", object.frame(7).detections);
    try {
      h.run();
      ADD_FAILURE() << "no error for: " << message;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect_error(object.whole(6), "frame 7: the places are of frame 6");
  auto elsewhere = object.whole(7);
  elsewhere->cloud = std::make_shared<PointCloud>();
  expect_error(elsewhere, "frame 7: the places and the detections index different clouds");
}

TEST(StillPlacesStage, RefusesRulesOutsideTheirRangeByParameter) {
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.still_places")).empty());
  for (const char* bad : {"min_still_time: -1", "extent_margin: -0.1", "match_iou: 0", "merged_area_ratio: 1",
                          "forget_after: 0", "max_probability: 2", "max_place_samples: -1", "view_sector: 5",
                          "view_sector: -15"}) {
    const Diagnostics d = testing::StageHarness::validate(stage("experts.still_places", bad));
    EXPECT_FALSE(d.empty()) << bad;
  }
}

TEST(StillPlacesStage, ResetForgetsThePlaces) {
  testing::StageHarness h(stage("experts.still_places", "min_still_time: 2"));
  EXPECT_EQ(run(h, 0, 30).rows(), 1u);
  h.reset();
  EXPECT_EQ(run(h, 30, 49).rows(), 0u) << "after the reset the object has been seen for 1.8 s only";
}

}  // namespace
}  // namespace pnlidar
