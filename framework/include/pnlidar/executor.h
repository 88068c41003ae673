#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/export.h"
#include "pnlidar/payload.h"
#include "pnlidar/pipeline.h"

namespace pnlidar {

struct StageTiming {
  std::string name;
  std::string type;
  std::uint64_t calls = 0;
  double mean_ms = 0, median_ms = 0, p95_ms = 0, max_ms = 0, total_ms = 0;
};

struct Progress {
  std::uint64_t frames = 0;    // done so far
  std::uint64_t expected = 0;  // 0 when unknown
  double elapsed_s = 0;
};

struct ExecutorOptions {
  std::filesystem::path output_dir;             // empty: the run writes no files
  std::optional<std::uint64_t> max_frames;      // overrides the pipeline's `frames`
  std::function<void(const Progress&)> on_frame;  // called after every frame
  const std::atomic<bool>* stop = nullptr;      // set to end the run after the current frame
  // Continue a run that was stopped or killed: stages that keep state in output_dir (samples,
  // models) read it back at open instead of starting afresh (StageContext::resuming()).
  bool resume = false;
};

// How a run ended.
struct RunReport {
  enum class Outcome { Completed, Stopped, ConfigError, RuntimeError };
  Outcome outcome = Outcome::Completed;
  std::string error;  // for the error outcomes, every line naming its stage
  std::uint64_t frames = 0;
  // execution.on_error: skip_frame: the frames a stage failed on (counted in `frames` too),
  // and the first few errors, each naming its stage and frame.
  std::uint64_t frames_skipped = 0;
  std::vector<std::string> skip_errors;
  double wall_s = 0;
  std::vector<StageTiming> timings;  // in schedule order
  StageTiming frame_timing;          // whole frames: what a robot waits for each scan
  // Whole frames during which a background task (a retraining) was running, and the others:
  // what training in the background costs the frame loop.
  StageTiming frame_timing_busy, frame_timing_idle;
  std::string frame_times_csv;       // every frame's and every stage's milliseconds (box plots)
  nlohmann::json run_info;           // what ran: pipeline, overrides, every stage's resolved parameters
  nlohmann::json metrics = nlohmann::json::object();  // evaluator instance -> its metrics
  bool ok() const { return outcome == Outcome::Completed || outcome == Outcome::Stopped; }
};

class ExecutorImpl;

// Runs a validated pipeline frame by frame: every stage once per frame in topological
// order, on this thread; background tasks on the pipeline's worker threads. Given the same
// pipeline, input and seed, the outputs are the same.
class PNLIDAR_API Executor {
 public:
  Executor(ValidatedPipeline pipeline, ExecutorOptions options = {});
  ~Executor();  // closes if still open
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Opens every stage in schedule order. Throws ConfigError naming the stage on failure
  // (the stages already opened are closed again).
  void open();
  // Runs one frame. `inputs` feeds graph input streams by name. Returns false when a source
  // reported end of stream (nothing downstream ran). Throws RuntimeError naming the stage
  // and frame when a stage fails, unless the pipeline's execution.on_error is skip_frame:
  // then the rest of the frame is abandoned, counted (frames_skipped()) and logged.
  bool tick(const std::vector<std::pair<std::string, Packet>>& inputs = {});
  // The end of the stream: every stage's Stage::finish() once, in schedule order, as one more
  // pass of the graph (what a stage emits reaches its consumers' finish()). No frame may
  // follow. Does nothing when it already ran or a frame failed. close() calls it if it has not
  // run; run() calls it after the last frame, whatever ended the loop. Throws RuntimeError
  // naming the stage.
  void finish();
  // Before open(): what graph input stream `name` will carry, as a producer stage would say
  // it with StageContext::describe_output (for hosts and test harnesses feeding the graph).
  void describe_input(std::string_view name, nlohmann::json description);
  // After open(): what the producer of stream `name` announced (null if nothing).
  const nlohmann::json& stream_description(std::string_view name) const;
  // What stream `name` carried in the last frame (nullptr if nothing).
  Packet stream(std::string_view name) const;
  // Resets every stage's state (trackers, learners).
  void reset();
  // Runs finish() if it has not run, closes every stage, then finishes or cancels background
  // tasks. Idempotent. Collects
  // the evaluators' metrics. Throws RuntimeError if a stage failed to close (all are closed).
  void close();

  // open, frames until a source ends / the frame limit / a stop request, finish, close. Never
  // throws: every error is in the report, and stages are closed whatever happened.
  RunReport run();

  std::uint64_t frames_done() const;
  std::uint64_t frames_skipped() const;
  std::vector<StageTiming> timings() const;
  StageTiming frame_timing() const;
  StageTiming frame_timing_busy() const;  // frames with a background task running
  StageTiming frame_timing_idle() const;
  // "frame,frame_ms,background_tasks,<stage>,...": one row per frame (background_tasks: how many
  // were queued or running during it), a stage's cell empty when it was skipped.
  std::string frame_times_csv() const;
  nlohmann::json metrics() const;  // valid after close()
  const ValidatedPipeline& pipeline() const;

 private:
  std::unique_ptr<ExecutorImpl> impl_;
};

// {"frames": N, "wall_s": x, "frames_per_s": f, "frame": {"mean_ms", ...},
//  "stages": {"<instance>": {"type", "calls", "mean_ms", "median_ms", "p95_ms", ...}}}
PNLIDAR_API nlohmann::json timings_json(const RunReport& report);
// The resolved configuration of a validated pipeline: file, name, seed, overrides, and each
// stage's type, library and parameters (defaults included), for run.json.
PNLIDAR_API nlohmann::json pipeline_json(const ValidatedPipeline& pipeline);
// Writes <dir>/metrics.json, <dir>/timings.json, <dir>/frame_times.csv and <dir>/run.json,
// each atomically (temporary + rename).
PNLIDAR_API void write_run_outputs(const RunReport& report, const std::filesystem::path& dir);
// Writes `text` to `path` through a temporary file and a rename, so a reader never sees a
// half-written file and a crash never destroys the previous version.
PNLIDAR_API void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace pnlidar
