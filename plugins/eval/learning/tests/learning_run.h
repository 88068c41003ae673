#pragma once

// eval.learning's stage tests run it in a small pipeline: hand-made detections, truth and samples
// fed as graph inputs, and models (a ClassifierModel made here) and training sets handed to the
// resources by a test-only relay stage (fixture/resource_relay.cpp) at chosen frames.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/samples.h"

namespace pnlidar::learning_test {

inline constexpr const char* kSignature = "test.features/1";

// P(human) is one feature of the row, as it is.
class FeatureModel final : public ClassifierModel {
 public:
  FeatureModel(std::int64_t r, std::size_t feature, std::uint32_t dim = 2) : feature_(feature) {
    round = r;
    dimension = dim;
    signature = kSignature;
    positives = 10 + std::uint64_t(r);
    negatives = 20 + std::uint64_t(r);
  }
  std::string_view family() const override { return "test_feature"; }
  void predict(std::span<const float> rows, std::span<float> out) const override {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rows[i * dimension + feature_];
  }
  void save(const std::filesystem::path&) const override {}

 private:
  std::size_t feature_;
};

inline Box3 person_box(float x, float y) { return {{x - 0.25f, y - 0.25f, -0.8f}, {x + 0.25f, y + 0.25f, 0.9f}}; }

// One cluster of a frame: where it is, the classifier's decision, its feature row.
struct Cluster {
  float x, y;
  bool human;
  std::array<float, 2> row{0.5f, 0.5f};
};

inline std::shared_ptr<Detections> detections(std::uint64_t seq, std::int64_t round,
                                              const std::vector<Cluster>& clusters) {
  auto list = std::make_shared<ClusterList>();
  list->header.sequence = seq;
  auto features = std::make_shared<FeatureMatrix>();
  features->header.sequence = seq;
  features->signature = kSignature;
  features->dimension = 2;
  features->clusters = list;
  auto d = std::make_shared<Detections>();
  d->header.sequence = seq;
  d->model_round = round;
  for (const Cluster& c : clusters) {
    list->offsets.push_back(0);
    list->boxes.push_back(person_box(c.x, c.y));
    list->centroids.push_back({c.x, c.y, 0});
    features->values.insert(features->values.end(), c.row.begin(), c.row.end());
    d->probability.push_back(c.human ? 0.9f : 0.1f);
    d->human.push_back(c.human);
  }
  d->clusters = list;
  d->features = features;
  return d;
}

inline ObjectTruth object(const std::string& cls, float x, float y) {
  ObjectTruth o;
  o.cls = cls;
  o.box = person_box(x, y);
  o.centroid = {x, y, 0};
  o.point_count = 40;
  return o;
}

inline std::shared_ptr<GroundTruth> truth(std::uint64_t seq, std::vector<ObjectTruth> objects) {
  auto t = std::make_shared<GroundTruth>();
  t->header.sequence = seq;
  t->objects = std::move(objects);
  return t;
}

struct Ref {
  std::uint64_t sequence;
  std::int32_t cluster;
  std::array<float, 2> row{0.5f, 0.5f};
};

inline std::shared_ptr<SampleBatch> samples(std::uint64_t seq, int label, const std::vector<Ref>& refs) {
  auto b = std::make_shared<SampleBatch>();
  b->header.sequence = seq;
  b->signature = kSignature;
  b->dimension = 2;
  for (const Ref& r : refs) {
    b->values.insert(b->values.end(), r.row.begin(), r.row.end());
    b->labels.push_back(std::int8_t(label));
    b->origins.push_back({r.sequence, r.cluster, 1, label > 0 ? "p" : "n"});
  }
  return b;
}

inline std::shared_ptr<TrainingSet> training_set(std::uint64_t round, std::size_t positives, std::size_t negatives,
                                                 std::uint64_t seq) {
  auto s = std::make_shared<TrainingSet>();
  s->round = round;
  s->sequence = seq;
  s->signature = kSignature;
  s->dimension = 2;
  for (std::size_t i = 0; i < positives + negatives; ++i) {
    s->values.insert(s->values.end(), {0.f, 0.f});
    s->labels.push_back(i < positives ? 1 : -1);
  }
  return s;
}

// The pipeline: graph inputs, the relay and the stage under test ("learn").
class LearningRun {
 public:
  explicit LearningRun(const std::string& params, std::filesystem::path output = {},
                       nlohmann::json truth_description = nullptr) {
    const std::string yaml =
        "schema: pnlidar.pipeline/v1\nname: learning-eval-test\n"
        "inputs: [detections, truth, p, n, model_in, set_in]\nstages:\n"
        "  - name: relay\n    type: fixture.resource_relay\n"
        "    inputs: {model_in: model_in, set_in: set_in}\n"
        "  - name: learn\n    type: eval.learning\n"
        "    inputs: {detections: detections, truth: truth, p_samples: p, n_samples: n}\n"
        "    params: " +
        params + "\n";
    LoadOptions load;
    load.plugin_paths = {PNLIDAR_LEARNING_FIXTURE_DIR};
    ExecutorOptions run;
    run.output_dir = std::move(output);
    executor_ = std::make_unique<Executor>(load_pipeline_text(yaml, "test.yaml", load, registry_), run);
    if (!truth_description.is_null()) executor_->describe_input("truth", std::move(truth_description));
    executor_->open();
  }

  // One frame. `extra`: samples ("p", "n"), a model ("model_in") or a set ("set_in").
  void frame(std::shared_ptr<Detections> d, std::shared_ptr<GroundTruth> t,
             std::vector<std::pair<std::string, Packet>> extra = {}) {
    extra.emplace_back("detections", std::move(d));
    extra.emplace_back("truth", std::move(t));
    executor_->tick(extra);
  }
  nlohmann::json metrics() {
    executor_->close();
    return executor_->metrics()["learn"];
  }
  Executor& executor() { return *executor_; }

 private:
  StageRegistry registry_;
  std::unique_ptr<Executor> executor_;
};

inline const nlohmann::json& round_of(const nlohmann::json& m, std::int64_t round) {
  for (const auto& r : m["rounds"])
    if (r["round"] == round) return r;
  static const nlohmann::json none;
  ADD_FAILURE() << "no round " << round << " in " << m["rounds"].dump();
  return none;
}

// People A (4, 0) and B (6, 2), a group G (10, -5); background clusters elsewhere.
inline std::vector<ObjectTruth> scene() {
  return {object("pedestrian", 4, 0), object("pedestrian", 6, 2), object("group", 10, -5)};
}

}  // namespace pnlidar::learning_test
