#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "pnlidar/executor.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/samples.h"

namespace pnlidar {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;
using testing::StageHarness;

std::shared_ptr<SampleBatch> batch(std::uint64_t sequence, std::vector<std::int8_t> labels, std::vector<float> values,
                                   std::string signature = "f1,f2", std::uint32_t dimension = 2) {
  auto b = std::make_shared<SampleBatch>();
  b->header.sequence = sequence;
  b->signature = std::move(signature);
  b->dimension = dimension;
  b->labels = std::move(labels);
  b->values = std::move(values);
  return b;
}

// What a failing frame says.
std::string run_error(StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SamplesSink, WritesEveryRowBitForBitWithItsSidecar) {
  ScratchDir dir;
  const float third = 1.0f / 3.0f, tiny = 1e-30f, big = 3.4e38f;
  nlohmann::json metrics;
  {
    StageHarness h("type: sinks.samples\nname: gathered\n", {}, dir.path());
    h.push("samples", batch(4, {1, -1}, {third, -2.5f, tiny, 0.0f}));
    h.run();
    h.push("samples", batch(9, {-1}, {big, -third}));
    h.run();
    metrics = h.metrics()["gathered"];
  }
  const fs::path file = dir / "gathered.libsvm";
  const auto table = sample_files::read(file);
  EXPECT_EQ(table.about.signature, "f1,f2");
  EXPECT_EQ(table.about.dimension, 2u);
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.labels, (std::vector<std::int8_t>{1, -1, -1}));
  EXPECT_EQ(table.values, (std::vector<float>{third, -2.5f, tiny, 0.0f, big, -third}));
  EXPECT_EQ(testing::read_text(file).substr(0, 3), "+1 ");
  EXPECT_EQ(metrics["kind"], "samples_written");
  EXPECT_EQ(metrics["rows"], 3);
  EXPECT_EQ(metrics["positives"], 1);
  EXPECT_EQ(metrics["negatives"], 2);
  EXPECT_EQ(metrics["file"], file.string());
}

TEST(SamplesSink, FlushesEachFrameSoARunCutShortKeepsItsRows) {
  ScratchDir dir;
  StageHarness h("type: sinks.samples\nname: s\n", {}, dir.path());
  h.push("samples", batch(0, {1}, {1.0f, 2.0f}));
  h.run();
  EXPECT_EQ(testing::read_text(dir / "s.libsvm"), "+1 1:1 2:2\n");
  EXPECT_TRUE(fs::exists(dir / "s.libsvm.json"));
  h.push("samples", batch(1, {-1}, {3.0f, 4.0f}));
  h.run();
  EXPECT_EQ(testing::read_text(dir / "s.libsvm"), "+1 1:1 2:2\n-1 1:3 2:4\n");
}

TEST(SamplesSink, PutsTheFileWhereTheParameterSaysUnderTheOutputFolder) {
  ScratchDir dir;
  {
    StageHarness h("{type: sinks.samples, params: {file: train/people.txt}}", {}, dir.path());
    h.push("samples", batch(0, {1, -1}, {1, 2, 3, 4}));
    h.run();
    h.close();
  }
  EXPECT_EQ(sample_files::read(dir / "train/people.txt").rows(), 2u);
  EXPECT_EQ(nlohmann::json::parse(testing::read_text(dir / "train/people.txt.json")),
            (nlohmann::json{{"signature", "f1,f2"}, {"dimension", 2}}));
}

TEST(SamplesSink, LeavesNoSidecarWhenNoSampleArrived) {
  ScratchDir dir;
  {
    StageHarness h("type: sinks.samples\nname: s\n", {}, dir.path());
    h.push("samples", batch(0, {}, {}));
    h.run();
    h.close();
  }
  EXPECT_EQ(testing::read_text(dir / "s.libsvm"), "");
  EXPECT_FALSE(fs::exists(dir / "s.libsvm.json"));
}

TEST(SamplesSink, RefusesABatchOfAnotherFeatureSetNamingBoth) {
  ScratchDir dir;
  StageHarness h("type: sinks.samples\nname: s\n", {}, dir.path());
  h.push("samples", batch(3, {1}, {1, 2}));
  h.run();
  h.push("samples", batch(5, {1}, {1, 2, 3}, "f1,f2,f3", 3));
  const std::string error = run_error(h);
  EXPECT_NE(error.find("(frame 5) has features 'f1,f2,f3' (dimension 3)"), std::string::npos) << error;
  EXPECT_NE(error.find("(frame 3) has 'f1,f2' (dimension 2)"), std::string::npos) << error;
  EXPECT_EQ(sample_files::read(dir / "s.libsvm").rows(), 1u);  // the file stays readable
}

TEST(SamplesSink, HoldsTheFirstBatchToWhatTheProducerAnnounced) {
  ScratchDir dir;
  testing::StageHarnessOptions o;
  o.output_dir = dir.path();
  o.input_descriptions = {{"samples", {{"signature", "f1,f2,f3"}, {"dimension", 3}}}};
  StageHarness h("type: sinks.samples\nname: s\n", o);
  h.push("samples", batch(0, {1}, {1, 2}));
  const std::string error = run_error(h);
  EXPECT_NE(error.find("announcement of input 'samples' has 'f1,f2,f3' (dimension 3)"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "s.libsvm.json"));
}

TEST(SamplesSink, RefusesRowsTheReaderCouldNotReadBack) {
  ScratchDir dir;
  StageHarness h("type: sinks.samples\nname: s\n", {}, dir.path());
  h.push("samples", batch(7, {1, 0}, {1, 2, 3, 4}));
  EXPECT_NE(run_error(h).find("(frame 7): row 1 has label 0"), std::string::npos);
  h.push("samples", batch(8, {1, -1}, {1, 2, std::numeric_limits<float>::quiet_NaN(), 4}));
  EXPECT_NE(run_error(h).find("(frame 8): row 1 has a non-finite feature value"), std::string::npos);
  h.push("samples", batch(9, {1, -1}, {1, 2, 3}));
  EXPECT_NE(run_error(h).find("(frame 9): 3 values are not 2 rows of dimension 2"), std::string::npos);
  EXPECT_EQ(testing::read_text(dir / "s.libsvm"), "");
}

TEST(SamplesSink, RefusesToOpenWithoutAnOutputFolder) {
  try {
    StageHarness h("type: sinks.samples\nname: s\n");
    FAIL() << "opened without an output folder";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no output folder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--output"), std::string::npos) << e.what();
  }
}

// A one-stage pipeline fed from outside, run in `dir` (resumed or not).
void run_sink(const fs::path& dir, bool resume, std::vector<std::shared_ptr<SampleBatch>> batches) {
  StageRegistry registry;
  ValidatedPipeline vp = load_pipeline_text(
      "schema: pnlidar.pipeline/v1\ninputs: [batches]\nstages:\n"
      "  - {name: s, type: sinks.samples, inputs: {samples: batches}}\n",
      "<resume test>", LoadOptions{}, registry);
  ExecutorOptions o;
  o.output_dir = dir;
  o.resume = resume;
  Executor executor(std::move(vp), o);
  executor.open();
  for (auto& b : batches) executor.tick({{"batches", b}});
  executor.close();
}

TEST(SamplesSink, AResumedRunAppendsToTheFileOfTheRunItContinues) {
  ScratchDir dir;
  run_sink(dir.path(), false, {batch(0, {1, -1}, {1, 2, 3, 4})});
  run_sink(dir.path(), true, {batch(1, {1}, {5, 6})});
  EXPECT_EQ(sample_files::read(dir / "s.libsvm").labels, (std::vector<std::int8_t>{1, -1, 1}));
  // Resumed, the earlier sidecar fixes the feature set.
  EXPECT_THROW(run_sink(dir.path(), true, {batch(2, {1}, {1, 2, 3}, "f1,f2,f3", 3)}), std::runtime_error);
  // Not resumed, the file starts afresh.
  run_sink(dir.path(), false, {batch(3, {-1}, {7, 8})});
  EXPECT_EQ(sample_files::read(dir / "s.libsvm").labels, (std::vector<std::int8_t>{-1}));
}

TEST(SamplesSink, AResumedRunDropsARowTheEarlierRunWasCutShortIn) {
  ScratchDir dir;
  run_sink(dir.path(), false, {batch(0, {1, -1}, {1, 2, 3, 4})});
  { std::ofstream(dir / "s.libsvm", std::ios::app) << "+1 1:5 2:"; }  // killed mid-row
  run_sink(dir.path(), true, {batch(1, {-1}, {7, 8})});
  const auto table = sample_files::read(dir / "s.libsvm");
  EXPECT_EQ(table.labels, (std::vector<std::int8_t>{1, -1, -1}));
  EXPECT_EQ(table.values, (std::vector<float>{1, 2, 3, 4, 7, 8}));
}

}  // namespace
}  // namespace pnlidar
