// trackers.ukf in a pipeline, with eval.tracking on both of its outputs: the end-of-stream
// list reaches the consumers after the last frame and is not scored as a frame.

#include <gtest/gtest.h>

#include <string>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar {
namespace {

const std::string kPipeline = std::string(R"(schema: pnlidar.pipeline/v1
name: tracking-end-of-stream
seed: 5
stages:
  - name: source
    type: sources.simulator
    params: {scenario: )") + PNLIDAR_SCENARIO_DIR + R"(/tiny.yaml}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {min_points: 5, max_points: 30000}
  - name: humans
    type: filters.human_size
    inputs: {clusters: cluster.clusters}
  - name: track
    type: trackers.ukf
    inputs: {clusters: humans.clusters}
  - name: all
    type: eval.tracking
    inputs: {tracks: track.tracks, truth: source.truth}
  - name: people
    type: eval.tracking
    inputs: {tracks: track.people, truth: source.truth}
)";

TEST(TrackingPipeline, LiveTracksEndAtTheEndOfTheStreamAndBothOutputsAreScored) {
  StageRegistry registry;
  ValidatedPipeline pipeline;
  try {
    pipeline = load_pipeline_text(kPipeline, "end_of_stream.yaml", LoadOptions{}, registry);
  } catch (const ConfigError& e) {
    GTEST_SKIP() << "a stage of the pipeline is not in this build: " << e.what();
  }
  ExecutorOptions options;
  options.max_frames = 15;  // the frame limit ends the run, with tracks still alive
  Executor ex(std::move(pipeline), options);
  const RunReport r = ex.run();
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.frames, 15u);
  const auto& track = r.metrics["track"];
  ASSERT_GT(track["live_at_end"].get<int>(), 0) << track;
  EXPECT_EQ(track["ended_at_end_of_stream"], track["live_at_end"]);
  // The list after the last frame is no frame of the score: every object is not missed once more.
  const auto& all = r.metrics["all"];
  EXPECT_EQ(all["frames"], 15);
  EXPECT_GT(all["matches"].get<int>(), 0) << all;
  // Without a classifier there are no votes and so no people: every scored person is a miss,
  // nothing is a false positive.
  const auto& people = r.metrics["people"];
  EXPECT_EQ(people["frames"], 15);
  EXPECT_EQ(people["objects"], all["objects"]);
  EXPECT_EQ(people["fn"], people["objects"]);
  EXPECT_EQ(people["fp"], 0);
  EXPECT_EQ(track["person_votes"], 0);
  EXPECT_EQ(track["people_ended_at_end_of_stream"], 0);
  // The end-of-stream list is what the stream carries last.
  auto last = payload_cast<TrackList>(ex.stream("track.tracks"));
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->tracks.empty());
  EXPECT_EQ(last->ended.size(), track["live_at_end"].get<std::size_t>());
}

}  // namespace
}  // namespace pnlidar
