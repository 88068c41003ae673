// eval.tracking on a simulated robot whose odometry has drifted: an oracle tracker, which
// places every person at the centroid of their points by the robot's odometry pose, scores
// almost perfectly in the odometry frame and badly against the true world.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/floor_frames.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

constexpr std::uint32_t kMinPoints = 5;  // the oracle "detects" people with this many points

eval::SensorPose pose_of(const FrameHeader& h) {
  const Pose3& p = h.sensor_pose;
  return {p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
}

// Tracks at the centroids of people's points, placed by the cloud's (odometry) pose.
std::shared_ptr<TrackList> oracle_tracks(const PointCloud& cloud, const GroundTruth& truth) {
  std::map<std::int32_t, std::array<double, 4>> sums;  // id -> x, y, z, n
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (truth.point_instance[i] <= 0) continue;
    auto& s = sums[truth.point_instance[i]];
    s[0] += cloud.points[i].x, s[1] += cloud.points[i].y, s[2] += cloud.points[i].z, s[3] += 1;
  }
  auto tracks = std::make_shared<TrackList>();
  tracks->header = cloud.header;
  for (const auto& o : truth.objects) {
    auto it = sums.find(o.id);
    if (o.cls != "pedestrian" || it == sums.end() || it->second[3] < kMinPoints) continue;
    const auto& s = it->second;
    const std::array<float, 3> centroid{float(s[0] / s[3]), float(s[1] / s[3]), float(s[2] / s[3])};
    const eval::FloorPoint at = eval::sensor_to_fixed(pose_of(cloud.header), centroid);
    TrackState t;
    t.id = 1000 + o.id;
    t.now.x = at.x, t.now.y = at.y;
    t.hits = 10;
    tracks->tracks.push_back(t);
  }
  return tracks;
}

TEST(SimulatedTracking, OdometryDriftIsNotChargedToTheTracker) {
  const std::string source = "type: sources.simulator\nparams: {scenario: " + std::string(PNLIDAR_SCENARIO_DIR) +
                             "/atrium_moving.yaml, first_frame: 4000, frames: 15, seed: 3}\n";
  std::unique_ptr<testing::StageHarness> sim;
  try {
    sim = std::make_unique<testing::StageHarness>(source);
  } catch (const ConfigError& e) {
    GTEST_SKIP() << "sources.simulator is not available in this build: " << e.what();
  }
  const std::string params = "params: {min_points: " + std::to_string(kMinPoints) + ", frame: ";
  testing::StageHarness odometry("type: eval.tracking\n" + params + "odometry}\n");
  testing::StageHarness world("type: eval.tracking\n" + params + "world}\n");
  double drift = 0;
  while (sim->run()) {
    auto cloud = sim->output<PointCloud>("cloud");
    auto truth = sim->output<GroundTruth>("truth");
    const Pose3 &o = cloud->header.sensor_pose, &t = truth->header.sensor_pose;
    const double turn = std::remainder(o.yaw - t.yaw, 2 * std::numbers::pi);
    drift = std::max(drift, std::hypot(o.x - t.x, o.y - t.y) + 5.0 * std::abs(turn));
    auto tracks = oracle_tracks(*cloud, *truth);
    for (auto* eval : {&odometry, &world}) {
      eval->push("tracks", tracks);
      eval->push("truth", truth);
      eval->push("scan", cloud);
      eval->run();
    }
  }
  // The premise: at 5 m, odometry is off by more than a metre from the truth.
  ASSERT_GT(drift, 1.0);
  auto m = odometry.metrics()["stage"];
  auto w = world.metrics()["stage"];
  ASSERT_GT(m["objects"].get<int>(), 30);
  EXPECT_GE(m["mota"].get<double>(), 0.97) << m.dump();
  EXPECT_LT(m["motp"].get<double>(), 0.25) << m.dump();  // centroid of the seen side vs body centre
  EXPECT_EQ(m["id_switches"], 0);
  EXPECT_LT(w["mota"].get<double>(), 0.5) << w.dump();
  RecordProperty("drift_at_5m", std::to_string(drift));
  RecordProperty("odometry_metrics", m.dump());
  RecordProperty("world_metrics", w.dump());
}

}  // namespace
}  // namespace pnlidar
