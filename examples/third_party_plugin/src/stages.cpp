// The adapter between the core (counter.h, which knows nothing of pnlidar) and the
// framework: each stage declares its contract (ports, parameters, category) and forwards
// to the core. Keep this layer thin; the logic worth testing lives in the core.

#include <cstdint>
#include <vector>

#include "count.h"
#include "counter.h"
#include "pnlidar/plugin.h"  // Stage, Contract, Params, PNLIDAR_PLUGIN

namespace example {
namespace {

using pnlidar::Category;

// Source: emits one example.Count per frame, `count` frames long, then ends the stream.
class TickerStage final : public pnlidar::Stage {
 public:
  static void declare(pnlidar::Contract& c) {
    c.doc("Emits start, start+step, ... one value per frame, then ends the stream")
        .category(Category::Source);
    c.output<Count>("value", "this frame's value");
    c.param<std::int64_t>("count", 10).at_least(0).doc("number of frames to emit");
    c.param<std::int64_t>("start", 1).doc("the first value");
    c.param<std::int64_t>("step", 1).doc("added to the value at every frame");
  }

  // Rules across parameters, checked with the whole pipeline before any stage opens; the
  // error points at the parameter's line in the pipeline file.
  static void validate(const pnlidar::Params& p, std::vector<pnlidar::ParamIssue>& issues) {
    if (!Ticker::fits(p.get<std::int64_t>("start"), p.get<std::int64_t>("step"),
                      p.get<std::uint64_t>("count")))
      issues.push_back({"step", "start + step * (count - 1) does not fit in a 64-bit integer"});
  }

  void open(pnlidar::StageContext& ctx, const pnlidar::Params& p) override {
    ticker_ = Ticker(p.get<std::int64_t>("start"), p.get<std::int64_t>("step"),
                     p.get<std::uint64_t>("count"));
    // Lets `pnlidar run` show progress and an ETA.
    ctx.set_expected_frames(ticker_.remaining());
  }

  void process(pnlidar::FrameContext& frame) override {
    std::optional<std::int64_t> v = ticker_.next();
    if (!v) return frame.end_of_stream();  // the run ends after this frame's call
    frame.emplace<Count>("value", *v);
  }

  void reset() override { ticker_.rewind(); }

 private:
  Ticker ticker_;
};

// Evaluator: sums the values it receives and reports them in metrics.json.
class SumStage final : public pnlidar::Stage {
 public:
  static void declare(pnlidar::Contract& c) {
    c.doc("Sums example.Count values; reports frames and sum as metrics")
        .category(Category::Evaluator);
    c.input<Count>("value", "the values to sum");
  }

  void process(pnlidar::FrameContext& frame) override {
    // An exception (here std::overflow_error) becomes an error naming this stage and frame.
    sum_.add(frame.in<Count>("value").value);
  }

  void reset() override { sum_.clear(); }

  // Read once after the run; written to metrics.json under this stage's instance name.
  nlohmann::json metrics() const override {
    return {{"kind", "example_sum"}, {"frames", sum_.count()}, {"sum", sum_.total()}};
  }

 private:
  RunningSum sum_;
};

}  // namespace
}  // namespace example

// The plugin's entry point: its name must be the one given to pnlidar_add_plugin().
// Stage type names are <family>.<name>; pick a family of your own so as not to collide
// with the built-in stages or other plugins.
PNLIDAR_PLUGIN(example_counter, "Example third-party plugin: a counter source and a sum evaluator") {
  registrar.add<example::TickerStage>("example.ticker");
  registrar.add<example::SumStage>("example.sum");
}
