// eval.tracking as a stage: frames of reference, which objects and tracks count, errors.

#include <gtest/gtest.h>

#include <numbers>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

FrameHeader header(std::uint64_t sequence, Pose3 pose, bool has_pose = true) {
  FrameHeader h;
  h.sequence = sequence;
  h.sensor_pose = pose;
  h.has_pose = has_pose;
  return h;
}

ObjectTruth person(std::int32_t id, double x, double y, int visibility = 0, std::uint32_t points = 50) {
  ObjectTruth o;
  o.id = id;
  o.cls = "pedestrian";
  o.visibility = visibility;
  o.point_count = points;
  o.world_position = {x, y};
  o.has_world_state = true;
  return o;
}

TrackState track(std::int64_t id, double x, double y, std::uint32_t hits = 10) {
  TrackState t;
  t.id = id;
  t.now.x = x, t.now.y = y;
  t.hits = hits;
  return t;
}

std::shared_ptr<GroundTruth> truth_of(FrameHeader h, std::vector<ObjectTruth> objects) {
  auto t = std::make_shared<GroundTruth>();
  t->header = h;
  t->objects = std::move(objects);
  return t;
}

std::shared_ptr<TrackList> tracks_of(FrameHeader h, std::vector<TrackState> tracks) {
  auto t = std::make_shared<TrackList>();
  t->header = h;
  t->tracks = std::move(tracks);
  return t;
}

std::shared_ptr<PointCloud> scan_of(FrameHeader h) {
  auto s = std::make_shared<PointCloud>();
  s->header = h;
  return s;
}

std::string stage(const std::string& params = "") { return "type: eval.tracking\nparams: {" + params + "}\n"; }

TEST(TrackingEvaluator, ReportsEveryCountOfPerfectTracks) {
  testing::StageHarness h(stage("frame: world"));
  for (std::uint64_t f = 0; f < 3; ++f) {
    const FrameHeader hd = header(f, {});
    h.push("truth", truth_of(hd, {person(1, 2 + 0.1 * f, 0), person(2, 0, 4)}));
    h.push("tracks", tracks_of(hd, {track(11, 2 + 0.1 * f, 0), track(12, 0, 4)}));
    h.run();
  }
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["kind"], "tracking");
  EXPECT_DOUBLE_EQ(m["mota"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["motp"].get<double>(), 0.0);
  EXPECT_EQ(m["matches"], 6);
  EXPECT_EQ(m["objects"], 6);
  EXPECT_EQ(m["gt_tracks"], 2);
  EXPECT_EQ(m["mostly_tracked"], 2);
  EXPECT_EQ(m["frames"], 3);
  for (const char* zero : {"id_switches", "fragmentations", "partially_tracked", "mostly_lost", "fp", "fn", "excused"})
    EXPECT_EQ(m[zero], 0) << zero;
}

// Truly at (10, 0) facing +x, the robot believes it is at (10.5, 1) facing +y. The person 2 m
// ahead (world (12, 0)) is where odometry puts "2 m ahead": (10.5, 3), and there is the track.
struct Drifted {
  Pose3 true_pose{10, 0, 0.8, 0, 0, 0};
  Pose3 odom_pose{10.5, 1, 0.8, 0, 0, std::numbers::pi / 2};
  nlohmann::json run(const std::string& params, bool connect_scan, bool tracks_have_pose) {
    testing::StageHarness h(stage(params));
    h.push("truth", truth_of(header(5, true_pose), {person(1, 12, 0)}));
    h.push("tracks", tracks_of(header(5, odom_pose, tracks_have_pose), {track(11, 10.5, 3)}));
    if (connect_scan) h.push("scan", scan_of(header(5, odom_pose)));
    h.run();
    return h.metrics()["stage"];
  }
};

TEST(TrackingEvaluator, MapsTheTruthIntoTheOdometryFrameSoDriftIsNoTrackingError) {
  Drifted d;
  auto m = d.run("", /*connect_scan=*/true, /*tracks_have_pose=*/false);
  EXPECT_EQ(m["matches"], 1);
  EXPECT_NEAR(m["motp"].get<double>(), 0.0, 1e-9);
  // Taken as true-world positions, the same track is 3.6 m off: a miss and a false positive.
  m = d.run("frame: world", true, false);
  EXPECT_EQ(m["matches"], 0);
  EXPECT_EQ(m["fn"], 1);
  EXPECT_EQ(m["fp"], 1);
  EXPECT_TRUE(m["motp"].is_null());
}

TEST(TrackingEvaluator, TakesTheOdometryPoseFromTheTracksWithoutAScan) {
  Drifted d;
  EXPECT_EQ(d.run("", /*connect_scan=*/false, /*tracks_have_pose=*/true)["matches"], 1);
}

TEST(TrackingEvaluator, RefusesTheOdometryFrameWithoutAnOdometryPose) {
  Drifted d;
  try {
    d.run("", false, false);
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("connect 'scan'"), std::string::npos) << e.what();
  }
}

TEST(TrackingEvaluator, RefusesAScanOfAnotherFrame) {
  testing::StageHarness h(stage());
  h.push("truth", truth_of(header(5, {}), {person(1, 1, 0)}));
  h.push("tracks", tracks_of(header(5, {}), {}));
  h.push("scan", scan_of(header(6, {})));
  EXPECT_THROW(h.run(), RuntimeError);
}

TEST(TrackingEvaluator, PlacesObjectsWithoutWorldStateByTheirCentroidAndTheTruePose) {
  testing::StageHarness h(stage("frame: world"));
  ObjectTruth o = person(1, 0, 0);
  o.has_world_state = false;
  o.centroid = {2.0f, 0.0f, -0.3f};  // 2 m ahead of a sensor at (1, 1) facing +y: world (1, 3)
  h.push("truth", truth_of(header(0, {1, 1, 0.8, 0, 0, std::numbers::pi / 2}), {o}));
  h.push("tracks", tracks_of(header(0, {}), {track(11, 1, 3)}));
  h.run();
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["matches"], 1);
  EXPECT_NEAR(m["motp"].get<double>(), 0.0, 1e-6);
}

TEST(TrackingEvaluator, ScoresFollowedClassesSeenWellEnoughAndExcusesTheRest) {
  testing::StageHarness h(stage("frame: world, min_points: 5, min_track_hits: 3"));
  ObjectTruth trolley = person(2, 0, 3);
  trolley.cls = "trolley";
  h.push("truth", truth_of(header(0, {}), {
                               person(1, 0, 0),           // scored
                               trolley,                   // not followed: a track on it is a false positive
                               person(3, 0, 6, 2, 0),     // hidden: don't care
                               person(4, 0, 9, 1, 3),     // too few points: don't care
                               person(5, 0, 12),          // scored, but its only track is too young
                           }));
  h.push("tracks", tracks_of(header(0, {}), {track(11, 0, 0), track(12, 0, 3), track(13, 0, 6), track(14, 0, 9),
                                             track(15, 0, 12, /*hits=*/2)}));
  h.run();
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["objects"], 2);
  EXPECT_EQ(m["matches"], 1);
  EXPECT_EQ(m["fp"], 1);
  EXPECT_EQ(m["excused"], 2);
  EXPECT_EQ(m["fn"], 1);
  EXPECT_DOUBLE_EQ(m["mota"].get<double>(), 1.0 - 2.0 / 2.0);
}

TEST(TrackingEvaluator, CountsTracksOnUnscoredPeopleAsFalsePositivesWhenAsked) {
  testing::StageHarness h(stage("frame: world, excuse_unscored: false, max_visibility: 0"));
  h.push("truth", truth_of(header(0, {}), {person(1, 0, 0, /*visibility=*/1)}));
  h.push("tracks", tracks_of(header(0, {}), {track(11, 0, 0)}));
  h.run();
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["objects"], 0);
  EXPECT_EQ(m["fp"], 1);
  EXPECT_TRUE(m["mota"].is_null());  // no object to score
}

TEST(TrackingEvaluator, ANewSequenceAfterResetStartsNewTrajectories) {
  testing::StageHarness h(stage("frame: world"));
  for (std::int64_t track_id : {11, 99}) {
    h.push("truth", truth_of(header(0, {}), {person(1, 0, 0)}));
    h.push("tracks", tracks_of(header(0, {}), {track(track_id, 0, 0)}));
    h.run();
    h.reset();
  }
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["gt_tracks"], 2);
  EXPECT_EQ(m["id_switches"], 0);
  EXPECT_EQ(m["frames"], 2);
}

TEST(TrackingEvaluator, RefusesScoredObjectsWithoutIdsAndRepeatedTrackIds) {
  {
    testing::StageHarness h(stage("frame: world"));
    h.push("truth", truth_of(header(3, {}), {person(0, 0, 0)}));
    h.push("tracks", tracks_of(header(3, {}), {}));
    try {
      h.run();
      FAIL() << "expected an error";
    } catch (const RuntimeError& e) {
      EXPECT_NE(std::string(e.what()).find("of frame 3 has id 0"), std::string::npos) << e.what();
    }
  }
  testing::StageHarness h(stage("frame: world"));
  h.push("truth", truth_of(header(4, {}), {}));
  h.push("tracks", tracks_of(header(4, {}), {track(11, 0, 0), track(11, 5, 5)}));
  try {
    h.run();
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 4: two tracks of one frame have the same id 11"), std::string::npos)
        << e.what();
  }
}

TEST(TrackingEvaluator, ScoresOnlyTheFramesOfItsSequenceRange) {
  testing::StageHarness h(stage("frame: world, sequence_range: [10, 11]"));
  for (std::uint64_t seq : {5, 10, 11, 12}) {
    h.push("truth", truth_of(header(seq, {}), {person(1, 0, 0)}));
    // Right only on the scored frames; the others would be a miss and a false positive each.
    const double x = seq == 10 || seq == 11 ? 0.0 : 9.0;
    h.push("tracks", tracks_of(header(seq, {}), {track(7, x, 0)}));
    h.run();
  }
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["frames"], 2);
  EXPECT_EQ(m["frames_outside_sequence_range"], 2);
  EXPECT_EQ(m["fp"], 0);
  EXPECT_EQ(m["fn"], 0);
  EXPECT_DOUBLE_EQ(m["mota"].get<double>(), 1.0);
}

TEST(TrackingEvaluator, RefusesBadParameters) {
  for (const char* bad : {"max_distance: 0", "max_visibility: 3", "min_points: -1", "min_track_hits: -2",
                          "frame: map", "sequence_range: [5, 4]", "sequence_range: [-1, -1]",
                          "sequence_range: [1]"})
    EXPECT_FALSE(testing::StageHarness::validate(stage(bad)).empty()) << bad;
  EXPECT_TRUE(testing::StageHarness::validate(stage("max_distance: 1.0, frame: world")).empty());
}

}  // namespace
}  // namespace pnlidar
