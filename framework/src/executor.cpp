#include "pnlidar/executor.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "runtime.h"
#include "task_pool.h"

namespace pnlidar {

namespace {

using Clock = std::chrono::steady_clock;

// splitmix64 of the pipeline seed and the instance name (FNV-1a): adding or renaming one
// stage never changes another stage's random stream.
std::uint64_t stage_seed(std::uint64_t pipeline_seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  std::uint64_t z = pipeline_seed + 0x9e3779b97f4a7c15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

StageTiming summarise(std::string name, std::string type, const std::vector<float>& durations_ms) {
  StageTiming t;
  t.name = std::move(name);
  t.type = std::move(type);
  t.calls = durations_ms.size();
  if (durations_ms.empty()) return t;
  std::vector<float> v = durations_ms;
  std::sort(v.begin(), v.end());
  double total = 0;
  for (float x : v) total += x;
  t.total_ms = total;
  t.mean_ms = total / double(v.size());
  t.median_ms = v.size() % 2 ? v[v.size() / 2] : 0.5 * (double(v[v.size() / 2 - 1]) + v[v.size() / 2]);
  t.p95_ms = v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size()))) - 1)];
  t.max_ms = v.back();
  return t;
}

std::string stage_label(const StageRuntime& rt) { return fmt::format("stage '{}' ({})", rt.name(), rt.type()); }

}  // namespace

constexpr std::size_t kSkipErrorsKept = 10;

class ExecutorImpl {
 public:
  ExecutorImpl(ValidatedPipeline p, ExecutorOptions o)
      : pipeline(std::move(p)), options(std::move(o)), pool(pipeline.spec.workers) {
    streams.resize(pipeline.streams.size());
    descriptions.resize(pipeline.streams.size());
    for (const auto& r : pipeline.resources) cells.push_back(std::make_unique<ResourceCell>(r.name, r.type));
    runtimes.reserve(pipeline.stages.size());
    for (const auto& vs : pipeline.stages) {
      auto rt = std::make_unique<StageRuntime>();
      rt->stage = &vs;
      rt->log = Logger(vs.config.name);
      rt->seed = stage_seed(pipeline.spec.seed, vs.config.name);
      rt->output_dir = options.output_dir;
      rt->pipeline_dir = pipeline.spec.dir;
      rt->deterministic = pipeline.spec.deterministic;
      rt->streams = &streams;
      rt->descriptions = &descriptions;
      rt->emitted.assign(vs.info->contract.outputs().size(), false);
      for (int r : vs.resources) rt->resources.push_back(cells[std::size_t(r)].get());
      rt->expected_frames = &expected_frames;
      rt->stop = options.stop;
      rt->resume = options.resume;
      queues.push_back(std::make_unique<StageTaskQueue>(pool, rt->log));
      rt->tasks = queues.back().get();
      contexts.push_back(std::make_unique<StageContext>(*rt));
      runtimes.push_back(std::move(rt));
    }
  }

  void commit_resources() {
    for (auto& c : cells) c->commit();
  }

  ValidatedPipeline pipeline;
  ExecutorOptions options;
  TaskPool pool;
  std::vector<Packet> streams;
  std::vector<nlohmann::json> descriptions;
  std::vector<std::unique_ptr<ResourceCell>> cells;
  std::vector<std::unique_ptr<StageRuntime>> runtimes;
  std::vector<std::unique_ptr<StageTaskQueue>> queues;
  std::vector<std::unique_ptr<StageContext>> contexts;
  std::uint64_t frames = 0;
  std::uint64_t frames_skipped = 0;      // execution.on_error: skip_frame
  std::vector<std::string> skip_errors;  // the first kSkipErrorsKept of them
  std::uint64_t expected_frames = 0;
  std::vector<float> frame_ms;  // whole-frame latency, every stage included
  std::vector<std::uint16_t> frame_tasks;  // background tasks in flight during each frame
  bool opened = false, closed = false;
  // finished: the end-of-stream pass ran (no frame may follow). failed: a frame threw, so the
  // stages' states no longer describe one frame and that pass is skipped.
  bool finished = false, failed = false;
  nlohmann::json metrics = nlohmann::json::object();
};

Executor::Executor(ValidatedPipeline pipeline, ExecutorOptions options)
    : impl_(std::make_unique<ExecutorImpl>(std::move(pipeline), std::move(options))) {}

Executor::~Executor() {
  try {
    close();
  } catch (const std::exception& e) {
    Logger("executor").error("{}", e.what());
  }
}

const ValidatedPipeline& Executor::pipeline() const { return impl_->pipeline; }
std::uint64_t Executor::frames_done() const { return impl_->frames; }
std::uint64_t Executor::frames_skipped() const { return impl_->frames_skipped; }
nlohmann::json Executor::metrics() const { return impl_->metrics; }

void Executor::open() {
  auto& I = *impl_;
  if (I.opened) return;
  I.opened = true;
  for (std::size_t i = 0; i < I.runtimes.size(); ++i) {
    StageRuntime& rt = *I.runtimes[i];
    detail::Outcome made;
    rt.handle = rt.stage->info->factory(made);
    detail::Outcome o = rt.handle ? rt.handle->open(*I.contexts[i], rt.stage->params) : made;
    if (!rt.handle && o.ok) o = {false, "the plugin's factory returned nothing", {}};
    if (!o.ok) {
      SourceLocation at = rt.stage->config.where;
      std::string msg = o.message;
      if (!o.param.empty() && rt.stage->params.has(o.param)) {
        const auto& e = rt.stage->params.entry(o.param);
        if (e.where.known()) at = e.where;
        msg = fmt::format("params.{} = {}: {}", o.param, to_string(e.value), o.message);
      }
      Diagnostics d;
      d.add(Diagnostic{at, rt.name(), rt.type(), "open failed: " + msg});
      rt.handle.reset();
      I.failed = true;  // a pipeline that never ran has no end-of-stream pass
      // Whatever opened before is closed again, so sinks flush what they have.
      try {
        close();
      } catch (const std::exception& e) {
        d.add(Diagnostic{{}, {}, {}, e.what()});
      }
      throw ConfigError(std::move(d));
    }
    rt.opened = true;
  }
  I.commit_resources();  // values published in open() are visible from the first frame
}

namespace {
// on_error: skip_frame. The first errors are logged whole, then one in every 1,000, so a stage
// that fails on every frame of a day-long run neither floods the log nor goes unseen.
void skip_frame(ExecutorImpl& I, const StageContext& ctx, const std::string& error) {
  const std::uint64_t n = ++I.frames_skipped;
  if (I.skip_errors.size() < kSkipErrorsKept) I.skip_errors.push_back(error);
  if (n <= kSkipErrorsKept || n % 1000 == 0)
    ctx.log().warn("frame skipped (execution.on_error: skip_frame; {} so far): {}", n, error);
}
}  // namespace

bool Executor::tick(const std::vector<std::pair<std::string, Packet>>& inputs) {
  auto& I = *impl_;
  if (!I.opened) open();
  if (I.closed) throw RuntimeError("the pipeline is closed");
  if (I.finished) throw RuntimeError("the stream has ended (finish() ran): no frame may follow");
  std::fill(I.streams.begin(), I.streams.end(), nullptr);
  for (const auto& [name, packet] : inputs) {
    bool found = false;
    for (int s : I.pipeline.graph_inputs) {
      if (I.pipeline.streams[std::size_t(s)].name != name) continue;
      I.streams[std::size_t(s)] = packet;
      found = true;
    }
    if (!found) throw RuntimeError(fmt::format("'{}' is not a graph input of this pipeline", name));
  }
  auto frame_start = Clock::now();
  const std::size_t tasks_at_start = I.pool.pending();
  I.commit_resources();
  const std::uint64_t index = I.frames;
  for (std::size_t i = 0; i < I.runtimes.size(); ++i) {
    StageRuntime& rt = *I.runtimes[i];
    // A stage runs when every required input arrived; otherwise it is skipped this frame
    // and its outputs stay empty (which skips its consumers in turn).
    const auto& specs = rt.contract().inputs();
    bool ready = true;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      int s = rt.stage->input_streams[k];
      if (!specs[k].optional && (s < 0 || !I.streams[std::size_t(s)])) ready = false;
    }
    if (!ready) continue;
    std::fill(rt.emitted.begin(), rt.emitted.end(), false);
    rt.end_of_stream = false;
    FrameContext frame(rt, *I.contexts[i], index);
    auto t0 = Clock::now();
    detail::Outcome o = rt.handle->process(frame);
    rt.durations_ms.push_back(std::chrono::duration<float, std::milli>(Clock::now() - t0).count());
    rt.duration_frames.push_back(std::uint32_t(index));
    if (!o.ok) {
      const std::string error = fmt::format("{}: frame {}: {}", stage_label(rt), index, o.message);
      if (I.pipeline.spec.on_error != PipelineSpec::OnError::SkipFrame) {
        I.failed = true;
        throw RuntimeError(error);
      }
      skip_frame(I, *I.contexts[i], error);
      break;  // the rest of this frame is abandoned
    }
    if (rt.end_of_stream) {
      rt.durations_ms.pop_back();  // the call that found nothing is not a frame
      rt.duration_frames.pop_back();
      return false;
    }
  }
  ++I.frames;
  I.frame_ms.push_back(std::chrono::duration<float, std::milli>(Clock::now() - frame_start).count());
  // A task submitted during this frame counts too: it runs beside the frames that follow.
  I.frame_tasks.push_back(std::uint16_t(std::min<std::size_t>(65535, std::max(tasks_at_start, I.pool.pending()))));
  if (I.options.on_frame) {
    // Elapsed time is the caller's to measure; progress reports count and expectation.
    I.options.on_frame(Progress{I.frames, I.expected_frames, 0.0});
  }
  return true;
}

void Executor::finish() {
  auto& I = *impl_;
  if (!I.opened) open();
  if (I.closed) throw RuntimeError("the pipeline is closed");
  if (I.finished || I.failed) return;
  I.finished = true;
  // One more pass of the graph: nothing from the sources, only what finish() calls emit.
  std::fill(I.streams.begin(), I.streams.end(), nullptr);
  I.commit_resources();
  for (std::size_t i = 0; i < I.runtimes.size(); ++i) {
    StageRuntime& rt = *I.runtimes[i];
    if (!rt.handle || !rt.opened) continue;
    std::fill(rt.emitted.begin(), rt.emitted.end(), false);
    FrameContext frame(rt, *I.contexts[i], I.frames);
    detail::Outcome o = rt.handle->finish(frame);
    if (!o.ok) {
      I.failed = true;
      throw RuntimeError(fmt::format("{}: at the end of the stream (after {} frames): {}", stage_label(rt), I.frames,
                                     o.message));
    }
  }
}

void Executor::describe_input(std::string_view name, nlohmann::json description) {
  auto& I = *impl_;
  for (int s : I.pipeline.graph_inputs)
    if (I.pipeline.streams[std::size_t(s)].name == name) {
      I.descriptions[std::size_t(s)] = std::move(description);
      return;
    }
  throw std::logic_error(fmt::format("'{}' is not an input stream of the pipeline", name));
}

const nlohmann::json& Executor::stream_description(std::string_view name) const {
  static const nlohmann::json none;
  const auto& I = *impl_;
  for (std::size_t s = 0; s < I.pipeline.streams.size(); ++s)
    if (I.pipeline.streams[s].name == name) return I.descriptions[s];
  return none;
}

Packet Executor::stream(std::string_view name) const {
  const auto& I = *impl_;
  for (std::size_t s = 0; s < I.pipeline.streams.size(); ++s)
    if (I.pipeline.streams[s].name == name) return I.streams[s];
  return nullptr;
}

void Executor::reset() {
  auto& I = *impl_;
  for (auto& rt : I.runtimes) {
    if (!rt->handle) continue;
    detail::Outcome o = rt->handle->reset();
    if (!o.ok) throw RuntimeError(fmt::format("{}: reset failed: {}", stage_label(*rt), o.message));
  }
}

void Executor::close() {
  auto& I = *impl_;
  if (I.closed || !I.opened) {
    I.closed = I.closed || I.opened;
    return;
  }
  std::vector<std::string> errors;
  // A host that ticks frames itself (a ROS node, the harness) gets the end-of-stream pass too.
  try {
    finish();
  } catch (const std::exception& e) {
    errors.push_back(e.what());
  }
  I.closed = true;
  // Close in schedule order: producers before consumers, sinks last to see everything.
  for (std::size_t i = 0; i < I.runtimes.size(); ++i) {
    StageRuntime& rt = *I.runtimes[i];
    if (!rt.handle || !rt.opened) continue;
    detail::Outcome o = rt.handle->close(*I.contexts[i]);
    if (!o.ok) errors.push_back(fmt::format("{}: close failed: {}", stage_label(rt), o.message));
  }
  I.pool.shutdown();
  for (std::size_t i = 0; i < I.runtimes.size(); ++i) {
    StageRuntime& rt = *I.runtimes[i];
    if (!rt.handle || !rt.opened) continue;
    nlohmann::json m;
    detail::Outcome o = rt.handle->metrics(m);
    if (!o.ok) {
      errors.push_back(fmt::format("{}: metrics failed: {}", stage_label(rt), o.message));
      continue;
    }
    if (m.is_null()) continue;
    if (!m.is_object() || !m.contains("kind")) {
      errors.push_back(fmt::format("{}: metrics must be an object with a \"kind\" field", stage_label(rt)));
      continue;
    }
    I.metrics[rt.name()] = std::move(m);
  }
  if (!errors.empty()) throw RuntimeError(fmt::format("{}", fmt::join(errors, "\n")));
}

std::vector<StageTiming> Executor::timings() const {
  std::vector<StageTiming> out;
  for (const auto& rt : impl_->runtimes) out.push_back(summarise(rt->name(), rt->type(), rt->durations_ms));
  return out;
}

StageTiming Executor::frame_timing() const { return summarise("frame", "", impl_->frame_ms); }

namespace {
StageTiming frames_where(const std::vector<float>& ms, const std::vector<std::uint16_t>& tasks, bool busy,
                         const char* name) {
  std::vector<float> picked;
  for (std::size_t f = 0; f < ms.size() && f < tasks.size(); ++f)
    if ((tasks[f] > 0) == busy) picked.push_back(ms[f]);
  return summarise(name, "", picked);
}
}  // namespace

StageTiming Executor::frame_timing_busy() const {
  return frames_where(impl_->frame_ms, impl_->frame_tasks, true, "frame_during_background_tasks");
}
StageTiming Executor::frame_timing_idle() const {
  return frames_where(impl_->frame_ms, impl_->frame_tasks, false, "frame_without_background_tasks");
}

std::string Executor::frame_times_csv() const {
  const auto& I = *impl_;
  std::string out = "frame,frame_ms,background_tasks";
  for (const auto& rt : I.runtimes) out += "," + rt->name();
  out += "\n";
  std::vector<std::size_t> next(I.runtimes.size(), 0);
  for (std::size_t f = 0; f < I.frame_ms.size(); ++f) {
    out += fmt::format("{},{:.4f},{}", f, I.frame_ms[f], f < I.frame_tasks.size() ? I.frame_tasks[f] : 0);
    for (std::size_t s = 0; s < I.runtimes.size(); ++s) {
      const StageRuntime& rt = *I.runtimes[s];
      out += ',';
      if (next[s] < rt.duration_frames.size() && rt.duration_frames[next[s]] == f)
        out += fmt::format("{:.4f}", rt.durations_ms[next[s]++]);
    }
    out += '\n';
  }
  return out;
}

RunReport Executor::run() {
  auto& I = *impl_;
  RunReport report;
  auto t0 = Clock::now();
  auto finish = [&] {
    report.frames = I.frames;
    report.frames_skipped = I.frames_skipped;
    report.skip_errors = I.skip_errors;
    report.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    report.timings = timings();
    report.frame_timing = frame_timing();
    report.frame_timing_busy = frame_timing_busy();
    report.frame_timing_idle = frame_timing_idle();
    report.frame_times_csv = frame_times_csv();
    report.run_info = pipeline_json(I.pipeline);
    report.metrics = I.metrics;
  };
  try {
    open();
  } catch (const ConfigError& e) {
    report.outcome = RunReport::Outcome::ConfigError;
    report.error = e.what();
    finish();
    return report;
  }
  std::optional<std::uint64_t> limit = I.options.max_frames ? I.options.max_frames : I.pipeline.spec.frames;
  try {
    while (!limit || I.frames < *limit) {
      if (I.options.stop && I.options.stop->load()) {
        report.outcome = RunReport::Outcome::Stopped;
        break;
      }
      if (!tick()) break;
    }
    // Also after the frame limit and a stop request: what the stages hold is still output.
    finish();
  } catch (const std::exception& e) {
    report.outcome = RunReport::Outcome::RuntimeError;
    report.error = e.what();
  }
  // Close whatever happened, so sinks flush and evaluators report the frames that ran.
  try {
    close();
  } catch (const std::exception& e) {
    if (report.outcome != RunReport::Outcome::RuntimeError) report.outcome = RunReport::Outcome::RuntimeError;
    report.error += (report.error.empty() ? "" : "\n") + std::string(e.what());
  }
  finish();
  return report;
}

}  // namespace pnlidar
