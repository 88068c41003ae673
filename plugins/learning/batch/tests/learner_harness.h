#pragma once

// learning.batch fed from graph inputs, with a probe stage that shows what it published, and
// hand-made sample batches. For the stage tests of this folder.

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/types/samples.h"

namespace pnlidar {

// Rows [sequence, k] labelled as given, from the expert "hand".
inline std::shared_ptr<SampleBatch> batch(std::uint64_t seq, const std::vector<std::int8_t>& labels,
                                          const std::string& signature = "test/1:a,b") {
  auto b = std::make_shared<SampleBatch>();
  b->header.sequence = seq;
  b->signature = signature;
  b->dimension = 2;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    b->values.push_back(float(seq));
    b->values.push_back(float(k));
    b->labels.push_back(labels[k]);
    b->origins.push_back({seq, std::int32_t(k), -1, "hand"});
  }
  return b;
}

using Inputs = std::vector<std::pair<std::string, Packet>>;

// The learner fed from graph inputs, and the probe that shows what it published (one frame later,
// when a published value becomes visible).
struct Learner {
  StageRegistry registry;
  std::unique_ptr<Executor> executor;

  // `extra_stages`: more pipeline stages, as YAML list items.
  explicit Learner(const std::string& params, const std::filesystem::path& output = {}, bool resume = false,
                   const std::string& extra_stages = "") {
    LoadOptions options;
    options.plugin_paths = {PNLIDAR_BATCH_FIXTURE_DIR};
    ValidatedPipeline vp = load_pipeline_text(
        "schema: pnlidar.pipeline/v1\nname: t\ninputs: [initial, positive, negative]\nstages:\n"
        "  - {name: learner, type: learning.batch, inputs: {initial: initial, positive: positive, negative: "
        "negative},\n"
        "     params: {" +
            params +
            "}}\n"
            "  - {name: probe, type: fixture.training_set_probe}\n" + extra_stages,
        "t.yaml", options, registry);
    ExecutorOptions eo;
    eo.output_dir = output;
    eo.resume = resume;
    executor = std::make_unique<Executor>(std::move(vp), eo);
  }
  // One frame; the training set that became visible in it, if any.
  std::shared_ptr<const TrainingSet> tick(const Inputs& inputs = {}) {
    executor->tick(inputs);
    return payload_cast<TrainingSet>(executor->stream("probe.set"));
  }
  nlohmann::json metrics() {
    executor->close();
    return executor->metrics()["learner"];
  }
};

}  // namespace pnlidar
