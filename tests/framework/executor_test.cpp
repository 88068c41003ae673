// The executor: schedule, fan-out, determinism, timings, shared resources with background
// tasks, and failures that close everything and name the stage.

#include <algorithm>
#include <fstream>
#include <sstream>

#include "fixtures/fixture_payloads.h"
#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "test_support.h"

namespace pnlidar::test {
namespace {

struct Loaded {
  StageRegistry registry;
  ValidatedPipeline pipeline;
};

std::unique_ptr<Loaded> load(const std::string& stages, std::vector<std::string> sets = {},
                             const std::string& extra = "") {
  auto l = std::make_unique<Loaded>();
  LoadOptions options;
  options.default_plugins = false;
  options.plugin_paths = {fixture("good")};
  options.sets = std::move(sets);
  l->pipeline = load_pipeline_text("schema: pnlidar.pipeline/v1\nname: t\n" + extra + "stages:\n" + stages, "t.yaml",
                                   options, l->registry);
  return l;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kFanOut = R"(
  - name: src
    type: fixture.counter
    params: {count: 4, start: 1}
  - name: x2
    type: fixture.scale
    inputs: {in: src.out}
  - name: x3
    type: fixture.scale
    inputs: {in: src.out}
    params: {factor: 3}
  - name: sum2
    type: fixture.sum
    inputs: {in: x2.out}
  - name: sum3
    type: fixture.sum
    inputs: {in: x3.out}
)";

TEST(Executor, RunsEveryFrameThroughAFanOutUntilTheSourceEnds) {
  auto l = load(kFanOut);
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.outcome, RunReport::Outcome::Completed);
  EXPECT_EQ(r.frames, 4u);
  // 1+2+3+4 = 10, scaled by 2 and by 3 on the two branches of the fan-out.
  EXPECT_DOUBLE_EQ(r.metrics["sum2"]["sum"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(r.metrics["sum3"]["sum"].get<double>(), 30.0);
  EXPECT_EQ(r.metrics["sum2"]["kind"], "sum");
}

TEST(Executor, RecordsPerStageTimings) {
  auto l = load(kFanOut);
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  ASSERT_EQ(r.timings.size(), 5u);
  for (const auto& t : r.timings) {
    EXPECT_EQ(t.calls, 4u) << t.name;
    EXPECT_GE(t.p95_ms, t.median_ms) << t.name;
    EXPECT_GE(t.max_ms, t.p95_ms) << t.name;
  }
  nlohmann::json j = timings_json(r);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["stages"]["x3"]["type"], "fixture.scale");
  EXPECT_EQ(j["stages"]["x3"]["calls"], 4);
  EXPECT_TRUE(j["stages"]["x3"].contains("median_ms"));
  EXPECT_EQ(j["frame"]["calls"], 4);
  double stage_sum = 0;
  for (const auto& t : r.timings) stage_sum += t.total_ms;
  EXPECT_GE(r.frame_timing.total_ms, stage_sum);  // a frame includes all of its stages
}

TEST(Executor, StopsAtTheFrameLimit) {
  auto l = load(kFanOut);
  ExecutorOptions o;
  o.max_frames = 2;
  Executor ex(std::move(l->pipeline), o);
  RunReport r = ex.run();
  EXPECT_EQ(r.frames, 2u);
  EXPECT_DOUBLE_EQ(r.metrics["sum2"]["sum"].get<double>(), 6.0);
}

TEST(Executor, GivesTheSameOutputsForTheSameSeed) {
  const char* stages = R"(
  - name: src
    type: fixture.counter
    params: {count: 20, noise: true}
  - name: sum
    type: fixture.sum
    inputs: {in: src.out}
)";
  auto run_with = [&](const std::string& seed) {
    auto l = load(stages, {}, "seed: " + seed + "\n");
    Executor ex(std::move(l->pipeline));
    return ex.run().metrics["sum"]["sum"].get<double>();
  };
  EXPECT_EQ(run_with("7"), run_with("7"));
  EXPECT_NE(run_with("7"), run_with("8"));
}

TEST(Executor, SkipsAStageWhoseInputDidNotArrive) {
  auto l = load(R"(
  - name: src
    type: fixture.counter
    params: {count: 6}
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 2, high: 3}
  - name: sum
    type: fixture.sum
    inputs: {in: w.out}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.frames, 6u);
  EXPECT_EQ(r.metrics["sum"]["frames"], 2);  // only 2 and 3 pass the window
  // The sum ran in frames 2 and 3 only: its column is empty in the others.
  std::stringstream rows(r.frame_times_csv);
  std::string row;
  std::getline(rows, row);
  std::vector<bool> ran;
  while (std::getline(rows, row)) ran.push_back(row.back() != ',');
  EXPECT_EQ(ran, (std::vector<bool>{false, false, true, true, false, false}));
  EXPECT_DOUBLE_EQ(r.metrics["sum"]["sum"].get<double>(), 5.0);
}

// A stage that fails on frame 3 of 10, between a recorder and an evaluator.
const char* kFailsAtFrame3 = R"(
  - name: src
    type: fixture.counter
    params: {count: 10}
  - name: rec
    type: fixture.record
    inputs: {in: src.out}
  - name: boom
    type: fixture.fail
    inputs: {in: src.out}
    params: {when: process, at_frame: 3}
  - name: sum
    type: fixture.sum
    inputs: {in: src.out}
)";

TEST(Executor, AnExceptionInProcessBecomesAnErrorNamingStageAndFrameAndKeepsWhatWasWritten) {
  TempDir tmp;
  auto l = load(kFailsAtFrame3);
  ExecutorOptions o;
  o.output_dir = tmp.path();
  Executor ex(std::move(l->pipeline), o);
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::RuntimeError);
  EXPECT_NE(r.error.find("stage 'boom' (fixture.fail): frame 3: deliberate failure in process"), std::string::npos)
      << r.error;
  // The frames before the failure were recorded and the evaluator still reports them.
  EXPECT_EQ(read(tmp / "rec.txt"), "0.000000\n1.000000\n2.000000\n3.000000\n");
  EXPECT_EQ(r.metrics["sum"]["frames"], 3);
}

// execution.on_error: skip_frame (a robot): the failing frame is abandoned from the failing stage
// on, counted and named, and the run goes on to the end.
TEST(Executor, OnErrorSkipFrameAbandonsOnlyTheFailingFrame) {
  TempDir tmp;
  auto l = load(kFailsAtFrame3, {}, "execution: {on_error: skip_frame}\n");
  ExecutorOptions o;
  o.output_dir = tmp.path();
  Executor ex(std::move(l->pipeline), o);
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::Completed) << r.error;
  EXPECT_EQ(r.frames, 10u);
  EXPECT_EQ(r.frames_skipped, 1u);
  ASSERT_EQ(r.skip_errors.size(), 1u);
  EXPECT_NE(r.skip_errors[0].find("stage 'boom' (fixture.fail): frame 3: deliberate failure in process"),
            std::string::npos) << r.skip_errors[0];
  EXPECT_EQ(r.metrics["sum"]["frames"], 9);  // after the failing stage, frame 3 did not run
  EXPECT_EQ(timings_json(r)["frames_skipped"], 1);
}

TEST(Executor, OnErrorTakesFailOrSkipFrame) {
  try {
    load("  - name: src\n    type: fixture.counter\n", {}, "execution: {on_error: ignore}\n");
    FAIL() << "on_error: ignore was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("execution.on_error must be fail or skip_frame"), std::string::npos) << e.what();
  }
}

TEST(Executor, AnExceptionInOpenIsAConfigurationErrorNamingTheStage) {
  auto l = load(R"(
  - name: boom
    type: fixture.fail
    params: {when: open}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::ConfigError);
  EXPECT_NE(r.error.find("t.yaml:5:5: stage 'boom' (fixture.fail): open failed: deliberate failure in open"),
            std::string::npos)
      << r.error;
}

TEST(Executor, AConsumerSeesWhatItsProducerAnnouncedAtOpen) {
  const char* stages = R"(
  - name: src
    type: fixture.counter
    params: {count: 2, unit: m}
  - name: x2
    type: fixture.scale
    inputs: {in: src.out}
    params: {expect_unit: m}
)";
  auto good = load(stages);
  Executor ok(std::move(good->pipeline));
  EXPECT_EQ(ok.run().outcome, RunReport::Outcome::Completed);

  auto bad = load(stages, {"x2.expect_unit=s"});
  Executor refused(std::move(bad->pipeline));
  RunReport r = refused.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::ConfigError);
  EXPECT_NE(r.error.find("stage 'x2' (fixture.scale): open failed: input 'in' is announced in m, not s"),
            std::string::npos)
      << r.error;
}

TEST(Executor, AParamErrorInOpenPointsAtTheParameter) {
  auto l = load(R"(
  - name: boom
    type: fixture.fail
    params: {when: param, file: data/x.txt}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::ConfigError);
  EXPECT_NE(r.error.find("t.yaml:7:33: stage 'boom' (fixture.fail): open failed: params.file = "), std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("data/x.txt: cannot read this file"), std::string::npos) << r.error;
}

TEST(Executor, AnExceptionInCloseIsReportedAfterClosingEveryStage) {
  TempDir tmp;
  auto l = load(R"(
  - name: src
    type: fixture.counter
    params: {count: 2}
  - name: boom
    type: fixture.fail
    params: {when: close}
  - name: sum
    type: fixture.sum
    inputs: {in: src.out}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::RuntimeError);
  EXPECT_NE(r.error.find("stage 'boom' (fixture.fail): close failed: deliberate failure in close"), std::string::npos);
  EXPECT_EQ(r.metrics["sum"]["frames"], 2);
}

// The end-of-stream pass (Stage::finish): fixture.hold emits its sum only there.
const char* kHoldBack = R"(
  - name: src
    type: fixture.counter
    params: {count: 4, start: 1}
  - name: hold
    type: fixture.hold
    inputs: {in: src.out}
  - name: via
    type: fixture.scale
    inputs: {in: hold.out}
  - name: direct
    type: fixture.sum
    inputs: {in: hold.out}
  - name: relayed
    type: fixture.sum
    inputs: {in: via.out}
)";

TEST(Executor, WhatAStageEmitsAtTheEndOfTheStreamReachesItsConsumersFinish) {
  auto l = load(kHoldBack);
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  ASSERT_EQ(r.outcome, RunReport::Outcome::Completed) << r.error;
  EXPECT_EQ(r.frames, 4u);
  // Nothing came out of hold during the frames: its consumers never processed a frame.
  EXPECT_EQ(r.metrics["direct"]["frames"], 0);
  // 1+2+3+4 arrived in the consumer's finish(), with the number of frames that ran as index.
  EXPECT_DOUBLE_EQ(r.metrics["direct"]["flushed"].get<double>(), 10.0);
  EXPECT_EQ(r.metrics["direct"]["flushed_at"], 4);
  // fixture.scale does nothing at the end of the stream: process() is not called on that pass,
  // so nothing is relayed past it.
  EXPECT_FALSE(r.metrics["relayed"].contains("flushed")) << r.metrics["relayed"];
  EXPECT_EQ(r.metrics["relayed"]["frames"], 0);
  // The pass is not a frame: no timing of it.
  for (const auto& t : r.timings)
    if (t.name == "hold") EXPECT_EQ(t.calls, 4u);
}

TEST(Executor, ARunStoppedByTheFrameLimitOrAStopRequestStillFlushes) {
  ExecutorOptions limited;
  limited.max_frames = 2;
  auto a = load(kHoldBack);
  RunReport r = Executor(std::move(a->pipeline), limited).run();
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.frames, 2u);
  EXPECT_DOUBLE_EQ(r.metrics["direct"]["flushed"].get<double>(), 3.0);  // 1 + 2

  std::atomic<bool> stop{true};
  ExecutorOptions stopped;
  stopped.stop = &stop;
  auto b = load(kHoldBack);
  r = Executor(std::move(b->pipeline), stopped).run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::Stopped);
  EXPECT_DOUBLE_EQ(r.metrics["direct"]["flushed"].get<double>(), 0.0);
  EXPECT_EQ(r.metrics["direct"]["flushed_at"], 0);
}

TEST(Executor, AHostThatTicksItselfGetsTheEndOfStreamPassOnceAtClose) {
  auto l = load(kHoldBack);
  Executor ex(std::move(l->pipeline));
  ASSERT_TRUE(ex.tick());
  ASSERT_TRUE(ex.tick());
  ex.finish();
  auto flushed = payload_cast<fixture::Number>(ex.stream("hold.out"));
  ASSERT_TRUE(flushed);
  EXPECT_DOUBLE_EQ(flushed->value, 3.0);
  EXPECT_THROW(ex.tick(), RuntimeError);  // no frame after the end of the stream
  ex.finish();                            // once only
  ex.close();
  EXPECT_DOUBLE_EQ(ex.metrics()["direct"]["flushed"].get<double>(), 3.0);

  auto m = load(kHoldBack);
  Executor implicit(std::move(m->pipeline));
  ASSERT_TRUE(implicit.tick());
  implicit.close();  // close() runs the pass it has not had
  EXPECT_DOUBLE_EQ(implicit.metrics()["direct"]["flushed"].get<double>(), 1.0);
}

TEST(Executor, AnExceptionInFinishIsAnErrorNamingTheStageAndEveryStageStillCloses) {
  auto l = load(R"(
  - name: src
    type: fixture.counter
    params: {count: 3, start: 1}
  - name: boom
    type: fixture.fail
    params: {when: finish}
  - name: sum
    type: fixture.sum
    inputs: {in: src.out}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::RuntimeError);
  EXPECT_NE(r.error.find("stage 'boom' (fixture.fail): at the end of the stream (after 3 frames): deliberate "
                         "failure in finish"),
            std::string::npos)
      << r.error;
  EXPECT_EQ(r.error.find("close failed"), std::string::npos) << r.error;  // reported once, not again by close
  EXPECT_EQ(r.metrics["sum"]["frames"], 3);
}

TEST(Executor, NoEndOfStreamPassAfterAFailedFrame) {
  auto l = load(R"(
  - name: src
    type: fixture.counter
    params: {count: 5, start: 1}
  - name: hold
    type: fixture.hold
    inputs: {in: src.out}
  - name: boom
    type: fixture.fail
    inputs: {in: src.out}
    params: {when: process, at_frame: 2}
  - name: direct
    type: fixture.sum
    inputs: {in: hold.out}
)");
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::RuntimeError);
  // hold saw frame 2 and boom did not: their states describe different frames, so nothing
  // is flushed from them.
  EXPECT_FALSE(r.metrics["direct"].contains("flushed")) << r.metrics["direct"];
}

TEST(Executor, StopsCleanlyWhenAskedTo) {
  std::atomic<bool> stop{true};
  auto l = load(kFanOut);
  ExecutorOptions o;
  o.stop = &stop;
  Executor ex(std::move(l->pipeline), o);
  RunReport r = ex.run();
  EXPECT_EQ(r.outcome, RunReport::Outcome::Stopped);
  EXPECT_EQ(r.frames, 0u);
  EXPECT_TRUE(r.metrics.contains("sum2"));
}

const char* kLearning = R"(
  - name: src
    type: fixture.counter
    params: {count: 12, start: 1}
  - name: train
    type: fixture.trainer
    inputs: {in: src.out}
    params: {every: 3, train_ms: 30, lag: 2}
  - name: classify
    type: fixture.model_reader
    inputs: {in: src.out}
)";

TEST(Executor, ABackgroundTaskPublishesAModelThatReadersSeeAtAFrameBoundary) {
  auto l = load(kLearning);
  Executor ex(std::move(l->pipeline));
  ex.open();
  std::vector<double> seen;
  while (ex.tick()) seen.push_back(payload_cast<fixture::Number>(ex.stream("classify.out"))->value);
  ex.close();
  ASSERT_EQ(seen.size(), 12u);
  // Round 1 starts at frame 2 (values 1..3, mean 2); deterministic mode waits for it at
  // frame 4 (= 2 + lag), so readers see it from frame 5 on. Round 2 starts at frame 5
  // (values 1..6, mean 3.5) and is visible from frame 8; round 3 (mean 5) from frame 11.
  std::vector<double> expected = {-1, -1, -1, -1, -1, 2, 2, 2, 3.5, 3.5, 3.5, 5};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(ex.metrics()["train"]["rounds"], 4);  // the 4th round finishes during close
}

TEST(Executor, FramesKeepFlowingWhileABackgroundTaskRuns) {
  auto l = load(kLearning, {"train.train_ms=300", "train.lag=1000"});
  Executor ex(std::move(l->pipeline));
  ex.open();
  auto t0 = std::chrono::steady_clock::now();
  int frames = 0;
  while (ex.tick()) ++frames;
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ex.close();
  EXPECT_EQ(frames, 12);
  // All 12 frames ran while the first 300 ms round was still training (deterministic
  // waiting only starts `lag` frames after a round began).
  EXPECT_LT(ms, 250.0);
}

TEST(Executor, TellsTheFramesThatRanBesideABackgroundTaskFromTheOthers) {
  // The first round is submitted in frame 2 (every 3 inputs) and trains for longer than the
  // whole run: frames 0 and 1 ran alone, frames 2 to 11 beside it.
  auto l = load(kLearning, {"train.train_ms=400", "train.lag=1000"});
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  EXPECT_EQ(r.frame_timing_idle.calls, 2u);
  EXPECT_EQ(r.frame_timing_busy.calls, 10u);
  EXPECT_EQ(r.frame_timing.calls, 12u);
  std::istringstream csv(r.frame_times_csv);
  std::string line;
  std::getline(csv, line);
  std::vector<int> tasks;
  while (std::getline(csv, line)) tasks.push_back(std::stoi(line.substr(line.find(',', line.find(',') + 1) + 1)));
  EXPECT_EQ(tasks, (std::vector<int>{0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}));
}

TEST(Executor, ARunEndsCleanlyWithATaskStillTraining) {
  auto l = load(kLearning, {"train.train_ms=100", "train.lag=1000", "src.count=3"});
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.metrics["train"]["rounds"], 1);
}

TEST(Executor, FeedsGraphInputsFromOutside) {
  auto l = load(R"(
  - name: s
    type: fixture.scale
    inputs: {in: numbers}
)",
                {}, "inputs: [numbers]\n");
  Executor ex(std::move(l->pipeline));
  ex.open();
  ASSERT_TRUE(ex.tick({{"numbers", std::make_shared<fixture::Number>(21)}}));
  EXPECT_DOUBLE_EQ(payload_cast<fixture::Number>(ex.stream("s.out"))->value, 42.0);
  EXPECT_THROW(ex.tick({{"nope", std::make_shared<fixture::Number>(1)}}), RuntimeError);
}

TEST(Executor, WritesMetricsAndTimingsAtomically) {
  TempDir tmp;
  auto l = load(kFanOut);
  Executor ex(std::move(l->pipeline));
  RunReport r = ex.run();
  write_run_outputs(r, tmp.path());
  auto metrics = nlohmann::json::parse(read(tmp / "metrics.json"));
  auto timings = nlohmann::json::parse(read(tmp / "timings.json"));
  EXPECT_EQ(metrics["sum3"]["sum"], 30.0);
  EXPECT_EQ(timings["frames"], 4);
  std::string csv = read(tmp / "frame_times.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "frame,frame_ms,background_tasks,src,x2,x3,sum2,sum3");
  EXPECT_EQ(timings["frame_without_background_tasks"]["calls"], 4);
  EXPECT_EQ(timings["frame_during_background_tasks"]["calls"], 0);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  for (const auto& e : std::filesystem::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace pnlidar::test
