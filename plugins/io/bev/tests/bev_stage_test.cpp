// sinks.bev in a pipeline's place: PNGs named by frame, an MP4, trails that follow frames that
// are not drawn, true and false positives against the truth, and nothing written without an
// output folder.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

struct Frame {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  std::shared_ptr<ClusterList> clusters = std::make_shared<ClusterList>();
  std::shared_ptr<Detections> detections = std::make_shared<Detections>();
  std::shared_ptr<GroundTruth> truth = std::make_shared<GroundTruth>();
  std::shared_ptr<TrackList> tracks = std::make_shared<TrackList>();
};

// A person at (5, 0) and a post at (0, 5), both detected human; a track walks east at y = -5.
Frame frame(std::uint64_t seq) {
  Frame f;
  FrameHeader h;
  h.sequence = seq;
  h.stamp = 0.1 * double(seq);
  h.has_pose = true;
  for (int i = 0; i < 40; ++i)
    f.cloud->points.push_back({5.0f + 0.1f * float(i % 5), -0.3f + 0.015f * float(i), -0.8f + 0.04f * float(i), 1, 0, 0, 0});
  for (int i = 0; i < 40; ++i) f.cloud->points.push_back({0.0f, 5.0f, -0.8f + 0.04f * float(i), 1, 0, 0, 0});
  f.cloud->header = h;
  f.clusters->header = h;
  f.clusters->cloud = f.cloud;
  std::vector<std::uint32_t> person, post;
  for (std::uint32_t i = 0; i < 40; ++i) person.push_back(i), post.push_back(i + 40);
  f.clusters->add(person);
  f.clusters->add(post);
  f.detections->header = h;
  f.detections->clusters = f.clusters;
  f.detections->probability = {0.9f, 0.8f};
  f.detections->human = {1, 1};
  f.detections->model_round = 0;
  f.truth->header = h;
  ObjectTruth o;
  o.cls = "pedestrian";
  o.box = f.clusters->boxes[0];
  f.truth->objects.push_back(o);
  f.tracks->header = h;
  TrackState t;
  t.id = 3;
  t.now.sequence = seq;
  t.now.stamp = h.stamp;
  t.now.x = -5 + 0.1 * double(seq), t.now.y = -5, t.now.vx = 1;
  t.now.cluster = 0;
  f.tracks->tracks.push_back(t);
  return f;
}

void feed(testing::StageHarness& h, const Frame& f) {
  h.push("cloud", f.cloud);
  h.push("clusters", f.clusters);
  h.push("detections", f.detections);
  h.push("truth", f.truth);
  h.push("tracks", f.tracks);
  h.run();
}

TEST(BevSink, WritesAPngPerDrawnFrameNamedByItsNumber) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.bev\nparams: {every: 2, size: 300, range: 10}", {}, dir.path());
    for (std::uint64_t k = 0; k < 5; ++k) feed(h, frame(k));
    EXPECT_EQ(h.metrics()["stage"]["frames_drawn"], 3);
    h.close();
  }
  for (const char* name : {"000000.png", "000002.png", "000004.png"}) {
    const cv::Mat img = cv::imread((dir / "bev" / name).string());
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_EQ(img.size(), cv::Size(300, 300));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bev" / "000001.png"));
  // Frame 4: the person (5 to 5.4 m east, 15 px a metre: x = 225 to 231) is a true positive,
  // in green; the post (5 m north: y = 75) a false positive, in red.
  const cv::Mat img = cv::imread((dir / "bev" / "000004.png").string());
  auto column_has = [&](int x, int y0, int y1, auto&& pred) {
    for (int y = y0; y <= y1; ++y)
      if (pred(img.at<cv::Vec3b>(y, x))) return true;
    return false;
  };
  auto green = [](const cv::Vec3b& c) { return c[1] > 180 && c[2] < 140; };
  auto red = [](const cv::Vec3b& c) { return c[2] > 200 && c[1] < 100; };
  bool tp = false, fp = false;
  for (int x = 215; x <= 235; ++x) tp = tp || column_has(x, 140, 160, green);
  for (int x = 140; x <= 160; ++x) fp = fp || column_has(x, 65, 85, red);
  EXPECT_TRUE(tp);
  EXPECT_TRUE(fp);
}

#ifdef PNLIDAR_BEV_VIDEO
TEST(BevSink, WritesOneMp4OfTheRun) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.bev\nparams: {format: mp4, size: 256}", {}, dir.path());
    for (std::uint64_t k = 0; k < 12; ++k) feed(h, frame(k));
    h.close();
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "bev" / "bev.mp4"));
  EXPECT_GT(std::filesystem::file_size(dir / "bev" / "bev.mp4"), 1000u);
  EXPECT_FALSE(std::filesystem::exists(dir / "bev" / "000000.png"));
}
#endif

TEST(BevSink, DrawsWhateverIsWiredAndNothingWithoutAnOutputFolder) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.bev", {}, dir.path());
    h.push("tracks", frame(0).tracks);
    h.run();
    h.close();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "bev" / "000000.png"));
  testing::StageHarness none("type: sinks.bev");
  none.push("cloud", frame(0).cloud);
  none.run();
  EXPECT_EQ(none.metrics()["stage"]["frames_drawn"], 0);
}

TEST(BevSink, KeepsEachDrawnFrameForLaterWhenAsked) {
  testing::ScratchDir dir;
  {
    testing::StageHarness h("type: sinks.bev\nparams: {every: 2, save_scenes: true}", {}, dir.path());
    for (std::uint64_t k = 0; k < 3; ++k) feed(h, frame(k));
    h.close();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "bev" / "scenes" / "000000.bev"));
  EXPECT_TRUE(std::filesystem::exists(dir / "bev" / "scenes" / "000002.bev"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bev" / "scenes" / "000001.bev"));
}

TEST(BevSink, RefusesAnEmptyColourScale) {
  EXPECT_FALSE(testing::StageHarness::validate("type: sinks.bev\nparams: {z_low: 1, z_high: 1}").empty());
}

}  // namespace
}  // namespace pnlidar
