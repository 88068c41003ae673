// sinks.tracks in a pipeline's place: a line per track and frame in each format, coasting
// tracks on request, positions moved into the sensor frame for KITTI.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

std::shared_ptr<TrackList> tracks(std::uint64_t seq) {
  auto t = std::make_shared<TrackList>();
  t->header.sequence = seq;
  t->header.has_pose = true;
  t->header.sensor_pose.x = 10, t->header.sensor_pose.z = 0.8, t->header.sensor_pose.yaw = M_PI / 2;
  TrackState a;
  a.id = 1, a.now.x = 10, a.now.y = 5, a.now.vy = 1, a.now.cluster = 0;  // 5 m ahead of the sensor
  TrackState b;
  b.id = 2, b.now.x = 0, b.now.y = 0, b.now.cluster = -1;  // coasting
  t->tracks = {a, b};
  return t;
}

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::istringstream in(testing::read_text(file));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TracksSink, WritesEveryTrackOfEveryFrameInBothFormats) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.tracks", {}, dir.path());
    for (std::uint64_t k : {3u, 4u}) {
      h.push("tracks", tracks(k));
      h.run();
    }
    h.close();
  }
  const auto mot = lines(dir / "tracks" / "tracks_mot.txt");
  ASSERT_EQ(mot.size(), 4u);
  EXPECT_EQ(mot[0], "4,1,9.700,4.700,0.600,0.600,1.0000,10.000,5.000,0");
  EXPECT_EQ(mot[3].substr(0, 4), "5,2,");
  const auto kitti = lines(dir / "tracks" / "tracks_kitti.txt");
  ASSERT_EQ(kitti.size(), 4u);
  // 5 m straight ahead of a sensor facing north, walking the way it faces; the box centre
  // 0.85 m above a floor 0.8 m below the sensor.
  EXPECT_EQ(kitti[0], "3 1 Pedestrian 0 0 -10 -1 -1 -1 -1 1.70 0.60 0.60 5.000 0.000 0.050 0.0000 1.0000");
}

TEST(TracksSink, LeavesCoastingTracksOutOnRequest) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.tracks\nparams: {coasting: false, format: mot}", {}, dir.path());
    h.push("tracks", tracks(0));
    h.run();
    h.close();
  }
  EXPECT_EQ(lines(dir / "tracks" / "tracks_mot.txt").size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(dir / "tracks" / "tracks_kitti.txt"));
}

}  // namespace
}  // namespace pnlidar
