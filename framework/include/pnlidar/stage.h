#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "pnlidar/contract.h"
#include "pnlidar/diagnostics.h"
#include "pnlidar/export.h"
#include "pnlidar/log.h"
#include "pnlidar/params.h"
#include "pnlidar/payload.h"
#include "pnlidar/resources.h"
#include "pnlidar/tasks.h"
#include "pnlidar/types/feature_set.h"

namespace pnlidar {

struct StageRuntime;  // the executor's bookkeeping for one stage instance

// What a stage instance may ask of the framework for its whole life. Owned by the executor.
class PNLIDAR_API StageContext {
 public:
  explicit StageContext(StageRuntime& rt) : rt_(rt) {}

  const std::string& name() const;  // instance name from the pipeline
  const std::string& type() const;  // e.g. "clustering.adaptive"
  const Logger& log() const;
  // Seed for this instance's random numbers: from the pipeline seed and the instance name,
  // so adding a stage never changes another stage's random stream.
  std::uint64_t seed() const;
  // Where this run writes files; empty when the run writes none (no --output).
  const std::filesystem::path& output_dir() const;
  // The pipeline file's folder (Path parameters are already resolved against it).
  const std::filesystem::path& pipeline_dir() const;
  // True when the pipeline asks for reproducible runs: stages that hand work to background
  // tasks must then make the result visible at a frame fixed in advance.
  bool deterministic() const;
  TaskQueue& tasks();
  // The resource the contract declared under `name` (bound to a pipeline-wide name).
  template <PayloadType T>
  Resource<T> resource(std::string_view name) const {
    return Resource<T>(resource_cell(name, T::kTypeName));
  }
  // Sources: how many frames they will produce, for progress and ETA (0 = unknown).
  void set_expected_frames(std::uint64_t n);
  // True once the run was asked to stop (Ctrl-C, --frames reached): long loops may end early.
  bool stop_requested() const;
  // True when this run continues an earlier one in the same output_dir (`run --resume`):
  // stages that keep state there (samples, models) read it back in open().
  bool resuming() const;

  // Producers, in open(): what output `port` will carry (a feature signature, a dimension),
  // so that stages downstream can refuse a mismatch in their own open(), before any frame.
  void describe_output(std::string_view port, nlohmann::json description);
  // Consumers, in open(): what the producer of input `port` said it will carry; null when it
  // said nothing or the port is unwired. Stages open in schedule order, producers first.
  const nlohmann::json& input_description(std::string_view port) const;
  // The typed form of both for streams of feature rows (FeatureMatrix, SampleBatch).
  void describe_features(std::string_view port, const FeatureSetDescription& features);
  // What the producer of input `port` announced: nullopt when it announced no feature set;
  // a malformed announcement throws std::runtime_error naming the port.
  std::optional<FeatureSetDescription> input_features(std::string_view port) const;

 private:
  ResourceCell* resource_cell(std::string_view name, std::string_view type) const;
  StageRuntime& rt_;
};

// One frame's view of a stage's ports.
class PNLIDAR_API FrameContext {
 public:
  FrameContext(StageRuntime& rt, StageContext& ctx, std::uint64_t index)
      : rt_(rt), ctx_(ctx), index_(index) {}

  // 0-based index of this frame in the run.
  std::uint64_t index() const { return index_; }
  StageContext& stage() { return ctx_; }

  // True when something arrived on input `port` this frame.
  bool has(std::string_view port) const { return input_packet(port) != nullptr; }
  // The payload on input `port`; throws RuntimeError when none arrived.
  template <PayloadType T>
  const T& in(std::string_view port) const {
    return *in_ptr_required<T>(port);
  }
  // The payload on input `port`, or nullptr when none arrived.
  template <PayloadType T>
  std::shared_ptr<const T> in_ptr(std::string_view port) const {
    return payload_cast<T>(input_packet(port));
  }
  Packet in_packet(std::string_view port) const { return input_packet(port); }

  // Emits `value` on output `port` (at most once per port per frame).
  template <PayloadType T>
  void out(std::string_view port, std::shared_ptr<const T> value) {
    output_packet(port, std::move(value), T::kTypeName);
  }
  // Creates a payload on output `port` and returns it for filling in during this call.
  template <PayloadType T, class... Args>
  T& emplace(std::string_view port, Args&&... args) {
    auto p = std::make_shared<T>(std::forward<Args>(args)...);
    T& ref = *p;
    output_packet(port, std::move(p), T::kTypeName);
    return ref;
  }
  // Sources: there are no more frames. Nothing emitted in this call is used. (Ignored in
  // Stage::finish, which is already past the end.)
  void end_of_stream();

 private:
  template <PayloadType T>
  std::shared_ptr<const T> in_ptr_required(std::string_view port) const {
    auto p = payload_cast<T>(input_packet(port));
    if (!p) missing_input(port, T::kTypeName);
    return p;
  }
  Packet input_packet(std::string_view port) const;
  [[noreturn]] void missing_input(std::string_view port, std::string_view type) const;
  void output_packet(std::string_view port, Packet p, std::string_view type);

  StageRuntime& rt_;
  StageContext& ctx_;
  std::uint64_t index_;
};

// Base class of every stage. A stage type also provides
//   static void declare(pnlidar::Contract&);      // ports, parameters, category, doc
// and may provide
//   static void validate(const pnlidar::Params&, std::vector<pnlidar::ParamIssue>&);
// for rules across parameters, checked with the pipeline before anything opens.
//
// Lifecycle: open (parameters already validated) -> process once per frame -> finish once
// after the last frame -> close.
// The framework never calls one instance from two threads at once. A stage may throw any
// std::exception from these methods: the framework turns it into an error naming the stage
// and, for ParamError, the parameter's place in the pipeline file.
class PNLIDAR_API Stage {
 public:
  virtual ~Stage();
  virtual void open(StageContext& ctx, const Params& params);
  virtual void process(FrameContext& frame) = 0;
  // The end of the stream: called once, after the last frame (a source's end_of_stream, the
  // frame limit, or a stop request) and before close(), so that stateful stages can emit what
  // they still hold (a tracker: its live tracks, as ended). It is one more pass of the graph
  // in schedule order: what a stage emits here arrives on its consumers' inputs in their own
  // finish(), never in process(). Nothing comes from the sources, so any input may be empty
  // (check frame.has()); frame.index() is the number of frames that ran. Not called when a
  // frame failed (the stages' states no longer describe the same frame). Default: nothing.
  virtual void finish(FrameContext& frame);
  // Flushes and releases. Called once even when an earlier frame failed.
  virtual void close(StageContext& ctx);
  // Stateful stages (trackers, learners) drop their state, as at the start of a sequence.
  virtual void reset();
  // Evaluators: the metrics so far, an object with a "kind" field (e.g. "segmentation").
  virtual nlohmann::json metrics() const;
};

// A problem found by a stage's static validate().
struct PNLIDAR_API ParamIssue {
  std::string param;  // the parameter it is about (its location is reported), or empty
  std::string message;

  // A framework-free core's problem text that starts with the parameter's name, as
  // "cell must be > 0" or "cell: must be > 0": an issue about that parameter, so that the
  // error points at where the pipeline file sets it. Text without a name is kept whole.
  static ParamIssue from_named_problem(std::string_view problem);
};

}  // namespace pnlidar
