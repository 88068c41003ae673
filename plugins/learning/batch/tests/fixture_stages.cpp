// Test-only stages: one puts each new value of the training_set resource on a stream, so a test
// can see what learning.batch published and in which frame it became visible; the other trains
// nothing but publishes a model of each new set's round a fixed number of frames later.

#include <algorithm>
#include <optional>
#include <vector>

#include "pnlidar/plugin.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/samples.h"

namespace pnlidar::fixtures {

class TrainingSetProbe : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("test fixture: emits the training set when a new one becomes visible").category(Category::Utility);
    c.reads<TrainingSet>("training_set");
    c.output<TrainingSet>("set");
  }
  void open(StageContext& ctx, const Params&) override { set_ = ctx.resource<TrainingSet>("training_set"); }
  void process(FrameContext& f) override {
    if (set_.version() == seen_) return;
    seen_ = set_.version();
    f.out<TrainingSet>("set", set_.get());
  }

 private:
  Resource<TrainingSet> set_;
  std::uint64_t seen_ = 0;
};

class RoundModel final : public ClassifierModel {
 public:
  explicit RoundModel(std::int64_t r) { round = r; }
  std::string_view family() const override { return "fixture"; }
  void predict(std::span<const float>, std::span<float> out) const override {
    for (float& p : out) p = 0.5f;
  }
  void save(const std::filesystem::path&) const override {}
};

class SlowTrainer : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("test fixture: publishes a model of each new training set's round `delay` frames after it is visible")
        .category(Category::Utility);
    c.reads<TrainingSet>("training_set");
    c.publishes<ClassifierModel>("model");
    c.publishes<ModelVerdict>("gate");
    c.param<std::int64_t>("delay", 3).at_least(0);
    c.param("refuse_rounds", std::vector<std::int64_t>{}).doc("rounds whose model the gate refuses");
  }
  void open(StageContext& ctx, const Params& p) override {
    set_ = ctx.resource<TrainingSet>("training_set");
    model_ = ctx.resource<ClassifierModel>("model");
    delay_ = std::uint64_t(p.get<std::int64_t>("delay"));
    gate_ = ctx.resource<ModelVerdict>("gate");
    refuse_ = p.get<std::vector<std::int64_t>>("refuse_rounds");
  }
  void process(FrameContext&) override {
    ++frame_;
    if (set_.version() != seen_) {
      seen_ = set_.version();
      pending_ = std::int64_t(set_.get()->round), due_ = frame_ + delay_;
    }
    if (pending_ && frame_ >= due_) {
      auto verdict = std::make_shared<ModelVerdict>();
      verdict->round = *pending_;
      verdict->candidate = std::make_shared<RoundModel>(*pending_);
      verdict->accepted = std::find(refuse_.begin(), refuse_.end(), *pending_) == refuse_.end();
      if (verdict->accepted) model_.publish(verdict->candidate);
      gate_.publish(verdict);
      pending_.reset();
    }
  }

 private:
  Resource<TrainingSet> set_;
  Resource<ClassifierModel> model_;
  Resource<ModelVerdict> gate_;
  std::vector<std::int64_t> refuse_;
  std::uint64_t seen_ = 0, delay_ = 0, frame_ = 0, due_ = 0;
  std::optional<std::int64_t> pending_;
};

}  // namespace pnlidar::fixtures

PNLIDAR_PLUGIN(learning_batch_fixture, "learning.batch test fixtures") {
  registrar.add<pnlidar::fixtures::TrainingSetProbe>("fixture.training_set_probe");
  registrar.add<pnlidar::fixtures::SlowTrainer>("fixture.slow_trainer");
}
