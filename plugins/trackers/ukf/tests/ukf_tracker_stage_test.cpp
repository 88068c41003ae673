#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

using testing::StageHarness;

// One frame's clusters: cluster k is `points` points all at centres[k] (sensor frame), so
// its centroid is exactly that point.
std::shared_ptr<ClusterList> clusters(std::uint64_t seq, double stamp, const Pose3& pose, bool has_pose,
                                      const std::vector<std::array<float, 3>>& centres, std::uint32_t points = 5) {
  auto cloud = std::make_shared<PointCloud>();
  auto list = std::make_shared<ClusterList>();
  list->header.sequence = seq;
  list->header.stamp = stamp;
  list->header.sensor_pose = pose;
  list->header.has_pose = has_pose;
  list->header.sensor = "vlp16";
  cloud->header = list->header;
  std::vector<std::vector<std::uint32_t>> members;
  for (const auto& c : centres) {
    std::vector<std::uint32_t> m;
    for (std::uint32_t i = 0; i < points; ++i) {
      m.push_back(std::uint32_t(cloud->points.size()));
      cloud->points.push_back({c[0], c[1], c[2], 10, 0, 0, 0});
    }
    members.push_back(std::move(m));
  }
  list->cloud = cloud;
  for (const auto& m : members) list->add(m);
  return list;
}

std::shared_ptr<const TrackList> run_frame(StageHarness& h, std::shared_ptr<ClusterList> in) {
  h.push("clusters", std::move(in));
  h.run();
  return h.output<TrackList>("tracks");
}

TEST(UkfTrackerStage, TracksInTheWorldFrameFromTheSensorPose) {
  StageHarness h("type: trackers.ukf");
  // A person standing at world (4, 7); the robot drives along +y with its sensor facing +y
  // (yaw pi/2), so the person is seen at a different sensor-frame place every scan.
  std::shared_ptr<const TrackList> out;
  for (int k = 0; k < 8; ++k) {
    const double sy = 0.2 * k;
    const Pose3 pose{1.0, sy, 0.8, 0, 0, std::numbers::pi / 2};
    // world = R(yaw) * local + t: local x = world y - sy, local y = -(world x - 1).
    const float lx = float(7 - sy), ly = float(-(4 - 1.0));
    out = run_frame(h, clusters(std::uint64_t(100 + k), 0.1 * k, pose, true, {{lx, ly, -0.3f}}));
    ASSERT_TRUE(out);
    EXPECT_EQ(out->header.sequence, std::uint64_t(100 + k));
    EXPECT_EQ(out->tracks.size(), k >= 3 ? 1u : 0u) << "frame " << k;  // born at the 4th observation
  }
  const TrackState& t = out->tracks.at(0);
  EXPECT_EQ(t.id, 1);
  EXPECT_EQ(t.age, 4u);
  EXPECT_EQ(t.hits, 8u);
  EXPECT_EQ(t.misses, 0u);
  // Not exact although the observations are: with a wide prior the unscented mean of the
  // range is longer than the range of the mean, so the first updates pull a little towards
  // the sensor (2 mm, 3 cm/s here), and the error decays.
  EXPECT_NEAR(t.now.x, 4.0, 0.005);
  EXPECT_NEAR(t.now.y, 7.0, 0.005);
  EXPECT_NEAR(t.now.vx, 0.0, 0.05);
  EXPECT_NEAR(t.now.vy, 0.0, 0.05);
  EXPECT_EQ(t.now.sequence, 107u);
  EXPECT_DOUBLE_EQ(t.now.stamp, 0.7);
  EXPECT_EQ(t.now.cluster, 0);
  EXPECT_GT(t.now.var_x, 0.0);
}

TEST(UkfTrackerStage, RollAndPitchTiltTheCentroidIntoTheWorld) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  // Pitched 90 degrees down: the sensor's +x points at the floor (world -z), its +z forward
  // (world +x). A centroid 2 m along the sensor's z is 2 m ahead in the world.
  const Pose3 pitched{0, 0, 0, 0, std::numbers::pi / 2, 0};
  auto out = run_frame(h, clusters(1, 0.0, pitched, true, {{0.5f, 0.0f, 2.0f}}));
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_NEAR(out->tracks[0].now.x, 2.0, 1e-6);
  EXPECT_NEAR(out->tracks[0].now.y, 0.0, 1e-6);
  // Rolled 90 degrees: the sensor's +z points to world -y... (roll about x: z -> -y).
  StageHarness r("{type: trackers.ukf, params: {birth_hits: 1}}");
  const Pose3 rolled{0, 0, 0, std::numbers::pi / 2, 0, 0};
  out = run_frame(r, clusters(1, 0.0, rolled, true, {{3.0f, 0.0f, 1.0f}}));
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_NEAR(out->tracks[0].now.x, 3.0, 1e-6);
  EXPECT_NEAR(out->tracks[0].now.y, -1.0, 1e-6);
}

TEST(UkfTrackerStage, WithoutAPoseTheSensorIsTheWorldOrigin) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  const Pose3 ignored{50, 50, 0, 0, 0, 1.0};  // has_pose = false: not used
  auto out = run_frame(h, clusters(1, 0.0, ignored, false, {{3.0f, -2.0f, 0.0f}}));
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_NEAR(out->tracks[0].now.x, 3.0, 1e-6);
  EXPECT_NEAR(out->tracks[0].now.y, -2.0, 1e-6);
}

TEST(UkfTrackerStage, SmallClustersAreNotObserved) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1, min_points: 4}}");
  auto out = run_frame(h, clusters(1, 0.0, {}, true, {{3, 0, 0}}, 3));
  EXPECT_TRUE(out->tracks.empty());
  out = run_frame(h, clusters(2, 0.1, {}, true, {{3, 0, 0}, {6, 2, 0}}, 4));
  EXPECT_EQ(out->tracks.size(), 2u);
}

// A track at (5, 0) coasts 10 scans, then a cluster appears 0.8 m beside where it should be.
std::int32_t cluster_taken_after_coasting(const std::string& params) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1, max_misses: 0, max_position_variance: 50, " + params + "}}");
  double stamp = 0;
  std::uint64_t seq = 0;
  for (int k = 0; k < 10; ++k) run_frame(h, clusters(++seq, stamp += 0.1, {}, true, {{5, 0, 0}}));
  for (int k = 0; k < 10; ++k) run_frame(h, clusters(++seq, stamp += 0.1, {}, true, {}));
  auto out = run_frame(h, clusters(++seq, stamp += 0.1, {}, true, {{5, 0.8f, 0}}));
  for (const TrackState& t : out->tracks)
    if (t.id == 1) return t.now.cluster;
  return -2;
}

TEST(UkfTrackerStage, ReachKeepsACoastingTrackOffANeighbour) {
  EXPECT_EQ(cluster_taken_after_coasting("reach: 0"), 0) << "the chi-square gate alone takes it";
  EXPECT_EQ(cluster_taken_after_coasting("reach: 0.5"), -1) << "0.8 m is beyond a 0.5 m reach";
  EXPECT_EQ(cluster_taken_after_coasting("reach: 0.5, reach_growth: 0.3"), 0) << "0.5 + 0.3 * 1.1 s = 0.83 m";
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {reach: -0.5}}").empty());
}

TEST(UkfTrackerStage, EndedTracksCarryTheirHistoryAndMetricsCount) {
  StageHarness h("{type: trackers.ukf, params: {filter: kalman, observation: cartesian, max_misses: 2}}");
  std::shared_ptr<const TrackList> out;
  for (int k = 0; k < 6; ++k) out = run_frame(h, clusters(std::uint64_t(k), 0.1 * k, {}, true, {{5, 1, 0}}));
  ASSERT_EQ(out->tracks.size(), 1u);
  out = run_frame(h, clusters(6, 0.6, {}, true, {}));
  EXPECT_TRUE(out->ended.empty());
  out = run_frame(h, clusters(7, 0.7, {}, true, {}));
  ASSERT_EQ(out->ended.size(), 1u);
  EXPECT_TRUE(out->tracks.empty());
  const TrackHistory& hist = out->ended[0];
  EXPECT_EQ(hist.id, 1);
  ASSERT_EQ(hist.points.size(), 5u);  // frames 3 to 7
  EXPECT_EQ(hist.points.front().sequence, 3u);
  EXPECT_EQ(hist.points.back().sequence, 7u);
  EXPECT_EQ(hist.points[2].cluster, 0);
  EXPECT_EQ(hist.points[3].cluster, -1);
  // A duplicate stamp is rejected: the track list is emitted, unchanged.
  run_frame(h, clusters(8, 0.8, {}, true, {{5, 1, 0}}));
  run_frame(h, clusters(9, 0.8, {}, true, {{5, 1, 0}}));
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["kind"], "tracker");
  EXPECT_EQ(m["frames"], 9);
  EXPECT_EQ(m["rejected_frames"], 1);
  EXPECT_EQ(m["rejected_observations"], 1);
  EXPECT_EQ(m["tracks_born"], 1);
  EXPECT_EQ(m["tracks_ended"], 1);
  EXPECT_EQ(m["ended_by_misses"], 1);
  EXPECT_EQ(m["max_live"], 1);
  EXPECT_EQ(m["live_at_end"], 0);
  EXPECT_NEAR(m["mean_live"].get<double>(), 4.0 / 9.0, 1e-12);  // live after frames 3, 4, 5, 6
  EXPECT_EQ(m["observations"], 7);
}

TEST(UkfTrackerStage, ObserveHumanUsesOnlyClustersTheDetectionsFlag) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1, observe: human}}");
  auto list = clusters(1, 0.0, {}, true, {{3, 0, 0}, {6, 2, 0}});
  auto det = std::make_shared<Detections>();
  det->clusters = list;
  det->probability = {0.2f, 0.9f};
  det->human = {0, 1};
  det->model_round = 0;
  h.push("clusters", list);
  h.push("detections", det);
  h.run();
  auto out = h.output<TrackList>("tracks");
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_NEAR(out->tracks[0].now.x, 6.0, 1e-6);
  EXPECT_EQ(out->tracks[0].now.cluster, 1);
  // Without detections (or with detections of another list) there is no knowing which to observe.
  h.push("clusters", clusters(2, 0.1, {}, true, {{3, 0, 0}}));
  EXPECT_THROW(h.run(), std::exception);
  h.push("clusters", clusters(3, 0.2, {}, true, {{3, 0, 0}}));
  h.push("detections", det);  // judges two clusters, the list has one
  EXPECT_THROW(h.run(), std::exception);
}

// Two clusters standing still; the classifier calls the first human (p_first) and the second
// not (0.1).
std::shared_ptr<Detections> verdicts(const std::shared_ptr<ClusterList>& list, std::vector<float> p,
                                     std::int64_t round = 0) {
  auto det = std::make_shared<Detections>();
  det->header = list->header;
  det->clusters = list;
  det->probability = std::move(p);
  for (float q : det->probability) det->human.push_back(q > 0.5f);
  det->model_round = round;
  return det;
}

std::vector<std::int64_t> ids_of(const std::vector<TrackState>& tracks) {
  std::vector<std::int64_t> ids;
  for (const TrackState& t : tracks) ids.push_back(t.id);
  return ids;
}

TEST(UkfTrackerStage, PeopleAreTheTracksTheClassifiersVotesConfirm) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  for (int k = 0; k < 4; ++k) {
    auto list = clusters(std::uint64_t(k), 0.1 * k, {}, true, {{3, 0, 0}, {6, 2, 0}});
    h.push("clusters", list);
    h.push("detections", verdicts(list, {0.9f, 0.1f}));
    h.run();
    auto all = h.output<TrackList>("tracks");
    auto people = h.output<TrackList>("people");
    ASSERT_TRUE(all && people);
    EXPECT_EQ(people->header.sequence, std::uint64_t(k));
    EXPECT_EQ(ids_of(all->tracks), (std::vector<std::int64_t>{1, 2})) << "frame " << k;
    // Born at frame 0 (its first vote); three votes of 0.9 make 6.6 >= 4 at frame 2.
    EXPECT_EQ(ids_of(people->tracks), k >= 2 ? std::vector<std::int64_t>{1} : std::vector<std::int64_t>{})
        << "frame " << k;
  }
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["person_votes"], 8);
  EXPECT_EQ(m["people_confirmed"], 1);
  EXPECT_EQ(m["people_released"], 0);
}

TEST(UkfTrackerStage, FramesWithoutAModelGiveNoVote) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  const float nan = std::nanf("");
  for (int k = 0; k < 5; ++k) {
    auto list = clusters(std::uint64_t(k), 0.1 * k, {}, true, {{3, 0, 0}});
    h.push("clusters", list);
    // No model for the first three frames, then a sure human: two votes are not three.
    h.push("detections", k < 3 ? verdicts(list, {nan}, -1) : verdicts(list, {0.99f}));
    h.run();
    EXPECT_TRUE(h.output<TrackList>("people")->tracks.empty()) << "frame " << k;
  }
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["unvoted_observations"], 3);
  EXPECT_EQ(m["person_votes"], 2);
}

TEST(UkfTrackerStage, AtTheEndOfTheStreamEveryLiveTrackEnds) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  for (int k = 0; k < 5; ++k) {
    auto list = clusters(std::uint64_t(10 + k), 0.1 * k, {}, true, {{3, 0, 0}, {6, 2, 0}});
    h.push("clusters", list);
    h.push("detections", verdicts(list, {0.9f, 0.1f}));
    h.run();
  }
  h.finish();
  auto all = h.output<TrackList>("tracks");
  auto people = h.output<TrackList>("people");
  ASSERT_TRUE(all && people);
  EXPECT_EQ(all->header.sequence, 14u);  // the last frame's header
  EXPECT_TRUE(all->tracks.empty());
  ASSERT_EQ(all->ended.size(), 2u);
  EXPECT_EQ(all->ended[0].id, 1);
  EXPECT_EQ(all->ended[1].id, 2);
  ASSERT_EQ(all->ended[0].points.size(), 5u);  // frames 10 to 14, its whole life
  EXPECT_EQ(all->ended[0].points.front().sequence, 10u);
  EXPECT_EQ(all->ended[0].points.back().sequence, 14u);
  EXPECT_NEAR(all->ended[1].points.back().x, 6.0, 0.01);  // the unscented range bias, as above
  // Only the person ends on the people output.
  EXPECT_TRUE(people->tracks.empty());
  ASSERT_EQ(people->ended.size(), 1u);
  EXPECT_EQ(people->ended[0].id, 1);
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_EQ(m["ended_at_end_of_stream"], 2);
  EXPECT_EQ(m["people_ended_at_end_of_stream"], 1);
  EXPECT_EQ(m["live_at_end"], 2);
}

TEST(UkfTrackerStage, APersonDeletedMidStreamEndsOnThePeopleOutputToo) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1, max_misses: 2, filter: kalman, observation: cartesian}}");
  for (int k = 0; k < 4; ++k) {
    auto list = clusters(std::uint64_t(k), 0.1 * k, {}, true, {{3, 0, 0}});
    h.push("clusters", list);
    h.push("detections", verdicts(list, {0.95f}));
    h.run();
  }
  ASSERT_EQ(h.output<TrackList>("people")->tracks.size(), 1u);
  std::shared_ptr<const TrackList> people;
  for (int k = 4; k < 6; ++k) {
    h.push("clusters", clusters(std::uint64_t(k), 0.1 * k, {}, true, {}));
    h.run();
    people = h.output<TrackList>("people");
  }
  EXPECT_TRUE(people->tracks.empty());
  ASSERT_EQ(people->ended.size(), 1u);
  EXPECT_EQ(people->ended[0].id, 1);
  EXPECT_EQ(people->ended[0].points.size(), 6u);
  // Nothing is left to end at the end of the stream.
  h.finish();
  EXPECT_TRUE(h.output<TrackList>("people")->ended.empty());
  EXPECT_TRUE(h.output<TrackList>("tracks")->ended.empty());
}

// A person seen for a second, then lost for five scans; a new person 1.5 m away (beyond the
// tracker's gate, within the relink distance) is confirmed two scans later.
struct TakeOver {
  std::shared_ptr<const TrackList> all, people;
  nlohmann::json metrics;
};
TakeOver lose_and_find(int relink_misses) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1, filter: kalman, observation: cartesian, "
                 "max_misses: 50, max_position_variance: 100, person_relink_seconds: 5, person_relink_distance: 2, "
                 "person_relink_misses: " + std::to_string(relink_misses) + "}}");
  TakeOver r;
  for (int k = 0; k < 20; ++k) {
    std::vector<std::array<float, 3>> centres;
    if (k < 10) centres.push_back({3, 0, 0});       // the person, then gone
    if (k >= 15) centres.push_back({4.5f, 0, 0});  // the newcomer
    auto list = clusters(std::uint64_t(k), 0.1 * k, {}, true, centres);
    h.push("clusters", list);
    h.push("detections", verdicts(list, std::vector<float>(centres.size(), 0.95f)));
    h.run();
    r.all = h.output<TrackList>("tracks"), r.people = h.output<TrackList>("people");
    if (k == 17) break;  // the newcomer's third vote: confirmed
  }
  r.metrics = h.metrics()["stage"];
  return r;
}

TEST(UkfTrackerStage, APersonLostLongEnoughIsTakenOverAndEndsAtOnce) {
  const TakeOver r = lose_and_find(5);  // track 1 has missed 8 scans
  EXPECT_EQ(ids_of(r.all->tracks), std::vector<std::int64_t>{2});
  ASSERT_EQ(r.all->ended.size(), 1u);
  EXPECT_EQ(r.all->ended[0].id, 1);
  // Track 2 carries person 1 on; track 1's history ends there under the identity it gave away.
  EXPECT_EQ(ids_of(r.people->tracks), std::vector<std::int64_t>{1});
  ASSERT_EQ(r.people->ended.size(), 1u);
  EXPECT_EQ(r.people->ended[0].id, 1);
  EXPECT_EQ(r.metrics["people_relinked"], 1);
  EXPECT_EQ(r.metrics["ended_by_takeover"], 1);
}

TEST(UkfTrackerStage, APersonMissingFewerScansThanRelinkMissesKeepsItsTrack) {
  const TakeOver r = lose_and_find(10);  // 8 missed scans are not 10
  EXPECT_EQ(ids_of(r.all->tracks), (std::vector<std::int64_t>{1, 2}));
  EXPECT_TRUE(r.all->ended.empty());
  EXPECT_EQ(ids_of(r.people->tracks), (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(r.metrics["people_relinked"], 0);
  EXPECT_EQ(r.metrics["ended_by_takeover"], 0);
}

TEST(UkfTrackerStage, DetectionsOfAnotherClusterListAreAnError) {
  StageHarness h("{type: trackers.ukf}");
  auto one = clusters(1, 0.0, {}, true, {{3, 0, 0}});
  auto two = clusters(1, 0.0, {}, true, {{3, 0, 0}, {5, 0, 0}});
  h.push("clusters", one);
  h.push("detections", verdicts(two, {0.9f, 0.9f}));
  try {
    h.run();
    FAIL() << "a mismatched detections list was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("stage 'stage' (trackers.ukf): frame 0: frame 1: the detections judge 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(UkfTrackerStage, BadListsAreErrorsAndBadCentroidsAreSkipped) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  auto bad = clusters(1, 0.0, {}, true, {{3, 0, 0}});
  bad->offsets.back() += 5;
  h.push("clusters", bad);
  EXPECT_THROW(h.run(), std::exception);
  auto nan = clusters(2, 0.1, {}, true, {{3, 0, 0}, {5, 5, 0}});
  nan->centroids[0][0] = std::nanf("");
  auto out = run_frame(h, nan);
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_NEAR(out->tracks[0].now.x, 5.0, 1e-6);
  EXPECT_EQ(h.metrics()["stage"]["rejected_observations"], 1);
}

TEST(UkfTrackerStage, ResetForgetsTracks) {
  StageHarness h("{type: trackers.ukf, params: {birth_hits: 1}}");
  run_frame(h, clusters(1, 5.0, {}, true, {{3, 0, 0}}));
  h.reset();
  auto out = run_frame(h, clusters(1, 0.0, {}, true, {{3, 0, 0}}));  // earlier stamp: fine after reset
  ASSERT_EQ(out->tracks.size(), 1u);
  EXPECT_EQ(out->tracks[0].id, 1);
}

TEST(UkfTrackerStage, CrossParameterRulesFailValidation) {
  EXPECT_TRUE(StageHarness::validate("type: trackers.ukf").empty());
  EXPECT_TRUE(StageHarness::validate("{type: trackers.ukf, params: {filter: kalman, observation: cartesian}}").empty());
  const Diagnostics kalman_polar = StageHarness::validate("{type: trackers.ukf, params: {filter: kalman}}");
  ASSERT_EQ(kalman_polar.size(), 1u);
  EXPECT_NE(kalman_polar.str().find("cartesian"), std::string::npos) << kalman_polar.str();
  const Diagnostics variance = StageHarness::validate("{type: trackers.ukf, params: {max_position_variance: 0.4}}");
  ASSERT_EQ(variance.size(), 1u);
  EXPECT_NE(variance.str().find("max_position_variance"), std::string::npos) << variance.str();
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {sigma_points: [1, 2, -4]}}").empty());
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {gate_probability: 1.0}}").empty());
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {association: hungarain}}").empty());
  const Diagnostics people = StageHarness::validate("{type: trackers.ukf, params: {person_release: 5}}");
  ASSERT_EQ(people.size(), 1u);
  EXPECT_NE(people.str().find("person_release"), std::string::npos) << people.str();
  EXPECT_NE(people.str().find("below person_confirm"), std::string::npos) << people.str();
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {person_confirm: 20}}").empty());
  EXPECT_FALSE(StageHarness::validate("{type: trackers.ukf, params: {person_probability_floor: 0.6}}").empty());
}

}  // namespace
}  // namespace pnlidar
