// Test-only stage: puts each new value of the training_set resource on a stream, so a test can
// see what learning.batch published and in which frame it became visible.

#include "pnlidar/plugin.h"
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

}  // namespace pnlidar::fixtures

PNLIDAR_PLUGIN(learning_batch_fixture, "learning.batch test fixtures") {
  registrar.add<pnlidar::fixtures::TrainingSetProbe>("fixture.training_set_probe");
}
