#pragma once

// A two-stage pipeline for classifier stage tests: test.feature_feeder (the fixture
// plugin: two-class rows, TrainingSets on a schedule) feeding the classifier under test,
// named "classify". Header-only; for test executables.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/types/detections.h"

namespace pnlidar::classify::testing {

struct PipelineOptions {
  std::vector<std::filesystem::path> plugins;  // the fixture folder and the plugin under test
  std::string feeder_params = "{}";            // YAML flow map
  std::string classifier_type;
  std::string classifier_params = "{}";
  bool deterministic = true;
  int workers = 1;
  std::filesystem::path output_dir;
  bool resume = false;  // continue the run in output_dir (`run --resume`)
  std::string extra_stages;  // more "  - name: ..." entries, appended
};

// The message of what `f` throws, or "no error".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

class ClassifierPipeline {
 public:
  explicit ClassifierPipeline(const PipelineOptions& o) {
    const std::string yaml = "schema: pnlidar.pipeline/v1\nname: classifier-test\nseed: 5\n"
                             "execution: {deterministic: " + std::string(o.deterministic ? "true" : "false") +
                             ", workers: " + std::to_string(o.workers) + "}\nstages:\n"
                             "  - name: feed\n    type: test.feature_feeder\n    params: " + o.feeder_params + "\n"
                             "  - name: classify\n    type: " + o.classifier_type + "\n"
                             "    inputs: {features: feed.features}\n    params: " + o.classifier_params + "\n" +
                             o.extra_stages;
    LoadOptions load;
    load.default_plugins = false;
    load.plugin_paths = o.plugins;
    ExecutorOptions run;
    run.output_dir = o.output_dir;
    run.resume = o.resume;
    executor_ = std::make_unique<Executor>(load_pipeline_text(yaml, "test.yaml", load, registry_), run);
  }

  // Runs one frame; the classifier's detections of it (nullptr once the feeder has ended).
  std::shared_ptr<const Detections> next() {
    if (!executor_->tick()) return nullptr;
    return payload_cast<Detections>(executor_->stream("classify.detections"));
  }
  Executor& executor() { return *executor_; }

 private:
  StageRegistry registry_;  // outlives the executor: the stage types live in it
  std::unique_ptr<Executor> executor_;
};

}  // namespace pnlidar::classify::testing
