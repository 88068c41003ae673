// An online-learning pipeline (tests/learning_pipeline.yaml: simulated atrium, experts.truth,
// learning.batch, classifiers.svm) stopped after some frames and resumed in the same output
// folder ends with the very samples and rounds of a run that was never stopped, and the resumed
// classifier has a model from its first frame. Skips when a stage is not in this build.

#include <gtest/gtest.h>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar {
namespace {

using testing::read_text;
using testing::ScratchDir;

// Runs `frames` frames of the pipeline into `output`; the run's metrics.
nlohmann::json run(const std::filesystem::path& output, std::uint64_t frames, bool resume) {
  StageRegistry registry;
  ValidatedPipeline vp = load_pipeline(PNLIDAR_LEARNING_PIPELINE, {}, registry);
  ExecutorOptions o;
  o.output_dir = output;
  o.max_frames = frames;
  o.resume = resume;
  Executor executor(std::move(vp), o);
  RunReport report = executor.run();
  EXPECT_TRUE(report.ok()) << report.error;
  return report.metrics;
}

TEST(ResumedPipeline, EndsWithTheSamplesAndRoundsOfAnUninterruptedRun) {
  ScratchDir dir;
  try {
    run(dir / "straight", 60, false);
  } catch (const ConfigError& e) {
    GTEST_SKIP() << "a stage of the learning pipeline is not in this build: " << e.what();
  }
  const auto first = run(dir / "resumed", 25, false);
  const auto first_rounds = first["learner"]["rounds"];
  ASSERT_GE(first_rounds.size(), 1u) << "no round in 25 frames: the test learns nothing";
  const std::string first_samples = read_text(dir / "resumed/samples/learner.libsvm");
  const auto m = run(dir / "resumed", 60, true);

  // The source replays frames 0-24: their samples are skipped, not pooled twice.
  const std::size_t before = std::size_t(std::count(first_samples.begin(), first_samples.end(), '\n'));
  EXPECT_EQ(m["learner"]["resumed"]["samples"], before);
  EXPECT_EQ(m["learner"]["skipped_replayed"], before);
  // Nothing lost, nothing twice: the files and rounds of a run that never stopped.
  for (const char* file : {"learner.libsvm", "learner.origins.csv", "learner_rounds.json"})
    EXPECT_EQ(read_text(dir / "resumed/samples" / file), read_text(dir / "straight/samples" / file)) << file;
  EXPECT_GT(m["learner"]["rounds"].size(), first_rounds.size());
  // The classifier goes on from the last model of the first run, and trains the later rounds only.
  const auto& c = m["classify"];
  EXPECT_EQ(c["resumed_from_round"], first["classify"]["current_round"]);
  EXPECT_EQ(c["frames_without_model"], 0);
  // The learner's last round, given out again at open, is the one the resumed model already has.
  ASSERT_EQ(c["skipped_rounds"].size(), 1u) << c["skipped_rounds"].dump();
  EXPECT_EQ(c["skipped_rounds"][0], first_rounds.back()["round"]);
  ASSERT_GE(c["rounds"].size(), 1u);
  EXPECT_GT(c["rounds"][0]["round"], c["resumed_from_round"]);
  EXPECT_EQ(c["current_round"], m["learner"]["rounds"].back()["round"]);
}

}  // namespace
}  // namespace pnlidar
