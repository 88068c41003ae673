// experts.p and experts.n as stages, on hand-made tracks and detections over many frames.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "pnlidar/diagnostics.h"
#include "stage_test_support.h"

namespace pnlidar {
namespace {

using namespace trajectory_testing;

// Track 7 (cluster 1) walks at (vx, vy) for `frames` scans, human at `human_frames`; track 2
// (cluster 0) is a wall, never human; cluster 2 is on no track.
Collected walk(testing::StageHarness& h, std::size_t frames, double vx, double vy, double variance,
               const std::set<std::size_t>& human_frames) {
  Collected c;
  for (std::size_t k = 0; k < frames; ++k) {
    Frame f = frame(k, 3, human_frames.count(k) ? std::set<std::size_t>{1} : std::set<std::size_t>{});
    f.tracks->tracks = {target(2, k, 0, 0, 0, 0.004, 3, 3), target(7, k, 1, vx, vy, variance)};
    if (auto b = feed(h, f)) c.batches.push_back(b);
  }
  return c;
}

TEST(PExpertStage, TurnsTheNonHumanClustersOfAWalkerOnceClassifiedHumanIntoPositives) {
  testing::StageHarness h(stage("experts.p"));
  const Collected c = walk(h, 60, 1.0, 0.0, 0.01, {10});
  ASSERT_EQ(c.rows(), 59u);
  std::set<std::uint64_t> frames;
  for (const auto& b : c.batches) {
    EXPECT_EQ(b->signature, "test/1:a,b");
    EXPECT_EQ(b->dimension, 2u);
    EXPECT_EQ(b->positives(), b->rows());
    for (std::size_t r = 0; r < b->rows(); ++r) {
      const SampleOrigin& o = b->origins[r];
      EXPECT_EQ(o.cluster, 1);
      EXPECT_EQ(o.track, 7);
      EXPECT_EQ(o.expert, "p");
      EXPECT_LE(o.sequence, b->header.sequence);
      EXPECT_EQ(b->row(r)[0], 1.0f);
      EXPECT_EQ(b->row(r)[1], float(100 * o.sequence + 1));  // the row of that frame's cluster
      EXPECT_TRUE(frames.insert(o.sequence).second) << "frame " << o.sequence << " twice";
    }
  }
  EXPECT_EQ(frames.count(10), 0u);  // the cluster classified human is no false negative
  EXPECT_EQ(c.batches.front()->header.sequence, 30u);  // 3 s tracked, 3 m walked
  const auto m = h.metrics()["expert"];
  EXPECT_EQ(m["kind"], "expert");
  EXPECT_EQ(m["expert"], "p");
  EXPECT_EQ(m["frames"], 60);
  EXPECT_EQ(m["trajectories_judged"], 2);  // the walker and the wall
  EXPECT_EQ(m["trajectories_accepted"], 1);
  EXPECT_EQ(m["samples"], 59);
  EXPECT_EQ(m["batches"], c.batches.size());
  EXPECT_EQ(m["failed"]["never_human"], 30);  // the wall, every judged frame
  EXPECT_EQ(m["failed"]["escorted"], 0);
  EXPECT_EQ(m["failed"]["too_wide"], 0);
}

TEST(PExpertStage, NeedsAHumanClusterUnlessRequireHumanIsOff) {
  testing::StageHarness gated(stage("experts.p"));
  EXPECT_EQ(walk(gated, 60, 1.0, 0.0, 0.01, {}).rows(), 0u);
  testing::StageHarness open(stage("experts.p", "require_human: false"));
  const Collected c = walk(open, 60, 1.0, 0.0, 0.01, {20});
  EXPECT_EQ(c.rows(), 60u);  // all the walker's clusters, the human one too; the wall is static
  for (const auto& o : c.origins()) EXPECT_EQ(o.track, 7);
}

TEST(PExpertStage, RefusesTooFastTooShortAndTooUncertainWalks) {
  testing::StageHarness fast(stage("experts.p"));
  EXPECT_EQ(walk(fast, 60, 2.0, 0.0, 0.01, {10}).rows(), 0u);
  testing::StageHarness slow(stage("experts.p"));
  EXPECT_EQ(walk(slow, 60, 0.4, 0.0, 0.01, {10}).rows(), 0u);  // 2.4 m: short of r_min = 3 m
  testing::StageHarness vague(stage("experts.p"));
  EXPECT_EQ(walk(vague, 60, 1.0, 0.0, 0.6, {10}).rows(), 0u);  // var_x + var_y = 0.6 m^2
  const auto m = vague.metrics()["expert"];
  EXPECT_EQ(m["failed"]["variance"], 30);
  EXPECT_EQ(m["trajectories_accepted"], 0);
}

TEST(PExpertStage, MeasuresSpeedAsTheNormOfTheVelocity) {
  // vx = 1, vy = -1: speed 1.41 m/s. Were it |vx + vy| = 0, both runs would fail min_speed.
  testing::StageHarness strict(stage("experts.p", "max_speed: 1.4"));
  EXPECT_EQ(walk(strict, 40, 1.0, -1.0, 0.01, {0}).rows(), 0u);
  testing::StageHarness loose(stage("experts.p", "max_speed: 1.45"));
  EXPECT_EQ(walk(loose, 40, 1.0, -1.0, 0.01, {0}).rows(), 39u);
}

TEST(PExpertStage, TakesTheLastObservationOfAnEndedTrackAndIgnoresStaleTrackPoints) {
  testing::StageHarness h(stage("experts.p", "require_human: false"));
  std::size_t rows = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    Frame f = frame(k, 3);
    f.tracks->tracks = {target(7, k, 1, 1.0, 0.0)};
    if (auto b = feed(h, f)) rows += b->rows();
  }
  EXPECT_EQ(rows, 40u);
  // A frame the tracker rejected: it reports its tracks as they were, with an old cluster
  // index that means nothing now (here beyond the frame's 2 clusters).
  Frame stale = frame(40, 2);
  stale.tracks->tracks = {target(7, 39, 2, 1.0, 0.0)};
  EXPECT_FALSE(feed(h, stale));
  // Deleted in frame 41, after one last update by cluster 0.
  Frame last = frame(41, 3);
  TrackHistory ended;
  ended.id = 7;
  for (std::uint64_t k = 0; k <= 39; ++k) ended.points.push_back(target(7, k, 1, 1.0, 0.0).now);
  ended.points.push_back(target(7, 41, 0, 1.0, 0.0).now);
  last.tracks->ended = {ended};
  auto b = feed(h, last);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->rows(), 1u);
  EXPECT_EQ(b->origins[0].sequence, 41u);
  EXPECT_EQ(b->origins[0].cluster, 0);
  EXPECT_EQ(b->origins[0].track, 7);
}

// Track 4 (cluster 2) stands at (5, 2), its centroid moving `sway` m and back every scan.
Collected stand(testing::StageHarness& h, std::size_t frames, double sway, bool human) {
  Collected c;
  for (std::size_t k = 0; k < frames; ++k) {
    Frame f = frame(k, 3, human ? std::set<std::size_t>{0, 2} : std::set<std::size_t>{});
    TrackState t = target(4, k, 2, 0, 0, 0.004, 5, 2);
    t.now.x += k % 2 ? sway : 0.0;
    f.tracks->tracks = {t};
    if (auto b = feed(h, f)) c.batches.push_back(b);
  }
  return c;
}

TEST(NExpertStage, TurnsTheHumanClustersOfAStaticObjectIntoNegatives) {
  testing::StageHarness h(stage("experts.n"));
  const Collected c = stand(h, 60, 0.002, true);
  ASSERT_EQ(c.rows(), 60u);
  EXPECT_EQ(c.batches.front()->header.sequence, 30u);  // 31 entries
  EXPECT_EQ(c.batches.front()->rows(), 31u);
  std::set<std::uint64_t> frames;
  for (const auto& b : c.batches) {
    EXPECT_EQ(b->negatives(), b->rows());
    for (const auto& o : b->origins) {
      EXPECT_EQ(o.cluster, 2);  // cluster 0 is human too, but on no track
      EXPECT_EQ(o.track, 4);
      EXPECT_EQ(o.expert, "n");
      EXPECT_TRUE(frames.insert(o.sequence).second);
    }
  }
  testing::StageHarness not_human(stage("experts.n"));
  EXPECT_EQ(stand(not_human, 60, 0.002, false).rows(), 0u);
}

TEST(NExpertStage, ASwayingPersonIsStaticOnlyWhenThePathBoundAllowsIt) {
  // Eq. 13 as written bounds each 3 cm step: static.
  testing::StageHarness per_step(stage("experts.n"));
  EXPECT_EQ(stand(per_step, 60, 0.03, true).rows(), 60u);
  testing::StageHarness tight(stage("experts.n", "max_path: 0.02"));
  EXPECT_EQ(stand(tight, 60, 0.03, true).rows(), 0u);
  // The authors' sum of the steps: 0.9 m of sway in 3 s > r_max = 0.2 m.
  testing::StageHarness h(stage("experts.n", "path_measure: total"));
  EXPECT_EQ(stand(h, 60, 0.03, true).rows(), 0u);
  testing::StageHarness loose(stage("experts.n", "path_measure: total, max_path: 1.0"));
  EXPECT_EQ(stand(loose, 60, 0.03, true).rows(), 60u);
  testing::StageHarness short_window(stage("experts.n", "path_measure: total, min_entries: 5, min_duration: 100"));
  // Over the latest 5 entries the sway adds up to 4 x 3 cm = 0.12 m only: static.
  EXPECT_EQ(stand(short_window, 60, 0.03, true).rows(), 60u);
}

// A 0.6 x 0.4 m box standing at world (5, 2), seen by a sensor that drives along x at `speed`
// and is turned by `yaw`; the box the clusterer gives is in the sensor frame.
std::size_t negatives_of_a_box_seen_while_driving(testing::StageHarness& h, double speed, double yaw,
                                                  double world_shift_after_3s) {
  std::size_t rows = 0;
  for (std::uint64_t k = 0; k < 100; ++k) {
    Frame f = frame(k, 1, {0});
    Pose3 pose;
    pose.x = speed * double(k) * kDt, pose.yaw = yaw;
    const double shift = k >= 30 ? world_shift_after_3s : 0.0;
    const double c = std::cos(yaw), s = std::sin(yaw);
    // World corners to the sensor frame, whose axis-aligned box is what the cluster list has.
    float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f};
    for (double wx : {4.7 + shift, 5.3 + shift})
      for (double wy : {1.8, 2.2}) {
        const double dx = wx - pose.x, dy = wy - pose.y;
        const float sx = float(c * dx + s * dy), sy = float(-s * dx + c * dy);
        lo[0] = std::min(lo[0], sx), hi[0] = std::max(hi[0], sx), lo[1] = std::min(lo[1], sy), hi[1] = std::max(hi[1], sy);
      }
    auto list = std::const_pointer_cast<ClusterList>(f.detections->clusters);
    list->boxes[0] = {{lo[0], lo[1], -0.5f}, {hi[0], hi[1], 0.5f}};
    for (auto* header : {&f.tracks->header, &f.detections->header}) header->sensor_pose = pose, header->has_pose = true;
    f.tracks->tracks = {target(4, k, 0, 0, 0, 0.004, 5 + shift, 2)};
    if (auto b = feed(h, f)) rows += b->rows();
  }
  return rows;
}

TEST(NExpertStage, JudgesStillnessByViewsInTheWorldFrame) {
  const std::string views = "still_lifetime: 5, still_radius: 0, still_extent_margin: 0.05";
  // The sensor drives 1 m/s past it: its box moves in the sensor frame but not in the world.
  testing::StageHarness driving(stage("experts.n", views));
  EXPECT_GT(negatives_of_a_box_seen_while_driving(driving, 1.0, 0.0, 0.0), 0u);
  // Turned by 30 degrees, the footprint's world bounds are those of the turned box: wider,
  // but the same in every frame.
  testing::StageHarness turned(stage("experts.n", views));
  EXPECT_GT(negatives_of_a_box_seen_while_driving(turned, 0.0, 0.5236, 0.0), 0u);
  // The same box moved 0.1 m at 3 s: not still.
  testing::StageHarness moved(stage("experts.n", views));
  EXPECT_EQ(negatives_of_a_box_seen_while_driving(moved, 1.0, 0.0, 0.1), 0u);
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.n", "still_lifetime: 5, still_radius: 0")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.n", "still_extent_margin: -1")).empty());
}

TEST(ExpertStages, RefuseTracksAndDetectionsOfDifferentFrames) {
  testing::StageHarness h(stage("experts.p"));
  Frame f = frame(5, 3);
  f.detections = frame(6, 3).detections;
  try {
    feed(h, f);
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("the tracks are of frame 5 but the detections of frame 6"), std::string::npos)
        << e.what();
  }
  testing::StageHarness n(stage("experts.n"));
  Frame g = frame(8, 2);
  g.tracks->tracks = {target(3, 8, 2, 0, 0)};  // cluster 2 of a 2-cluster frame
  try {
    feed(n, g);
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 8: track 3 was updated by cluster 2, but the detections judge 2 "
                                         "clusters"),
              std::string::npos)
        << e.what();
  }
  testing::StageHarness no_features(stage("experts.p"));
  Frame bare = frame(1, 2);
  bare.detections->features = nullptr;
  EXPECT_THROW(feed(no_features, bare), RuntimeError);
}

TEST(ExpertStages, PassOnTheAnnouncedFeatureSetAndRefuseAnother) {
  testing::StageHarnessOptions options;
  options.input_descriptions = {{"detections", {{"signature", "test/1:a,b"}, {"dimension", 2}}}};
  testing::StageHarness h(stage("experts.n"), options);
  EXPECT_EQ(h.output_description("samples"), (nlohmann::json{{"signature", "test/1:a,b"}, {"dimension", 2}}));
  options.input_descriptions = {{"detections", {{"signature", "other/1"}, {"dimension", 2}}}};
  testing::StageHarness other(stage("experts.p"), options);
  EXPECT_THROW(feed(other, frame(0, 1)), RuntimeError);
  // Without an announcement, the first frame fixes the set.
  testing::StageHarness first(stage("experts.p"));
  feed(first, frame(0, 1));
  Frame changed = frame(1, 1);
  std::const_pointer_cast<FeatureMatrix>(changed.detections->features)->signature = "test/2:a,b";
  EXPECT_THROW(feed(first, changed), RuntimeError);
}

TEST(ExpertStages, RefuseBrokenParameters) {
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "min_speed: 2, max_speed: 1.4")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.n", "min_entries: 1")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "max_entries: 1")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.n", "max_variance: 0")).empty());
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.p", "min_speed: 0.5, max_speed: 1.0")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "min_probability: 1")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.n", "max_probability: 0")).empty());
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.p", "min_probability: 0.05")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "max_width_ratio: 0.5")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "max_width_ratio: -1")).empty());
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.p", "max_width_ratio: 1.3")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "escort_distance: -1")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "escort_height: -0.1")).empty());
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.p", "escort_distance: 1.5, escort_height: 0.4")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.p", "max_median_width: -0.5")).empty());
  EXPECT_FALSE(testing::StageHarness::validate(stage("experts.still_places", "every_correction: 3")).empty());
  EXPECT_TRUE(testing::StageHarness::validate(stage("experts.n", "max_probability: 0.9")).empty());
}

TEST(ExpertStages, ResetForgetsTheTracks) {
  testing::StageHarness h(stage("experts.n"));
  stand(h, 20, 0.001, true);
  h.reset();
  // 20 more frames of the same id after the reset: 20 entries, not yet 31.
  Collected c;
  for (std::size_t k = 20; k < 40; ++k) {
    Frame f = frame(k, 3, {2});
    f.tracks->tracks = {target(4, k, 2, 0, 0, 0.004, 5, 2)};
    if (auto b = feed(h, f)) c.batches.push_back(b);
  }
  EXPECT_EQ(c.rows(), 0u);
}

}  // namespace
}  // namespace pnlidar
