// classifiers.random_trees as a drop-in for classifiers.svm: same ports and parameters.

#include <gtest/gtest.h>

#include "classifier_pipeline.h"
#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/detections.h"
#include "samples_file.h"
#include "synthetic_samples.h"

namespace pnlidar {
namespace {

using classify::testing::error_of;
using pnlidar::testing::ScratchDir;
using pnlidar::testing::StageHarness;
using pnlidar::testing::StageHarnessOptions;

TEST(RandomTreesStage, TrainsAtOpenSavesAndLoadsWithTheSameResults) {
  ScratchDir dir;
  const auto train = classify::testing::gaussian_blobs(60, 60, 10, 5.0, 1);
  const auto samples = classify::testing::write_samples_file(dir, "train.txt", "test.blobs/1", train);
  const auto test = classify::testing::gaussian_blobs(50, 50, 10, 5.0, 2);
  auto features = std::make_shared<FeatureMatrix>();
  features->signature = "test.blobs/1";
  features->dimension = 10;
  features->values = test.values;
  StageHarnessOptions o;
  o.input_descriptions = {{"features", {{"signature", "test.blobs/1"}, {"dimension", 10}}}};
  o.output_dir = dir.path() / "run";
  std::vector<float> first;
  {
    StageHarness h("type: classifiers.random_trees\nparams: {training_samples: " + samples.string() + ", trees: 40}", o);
    h.push("features", features);
    h.run();
    auto d = h.output<Detections>("detections");
    EXPECT_EQ(d->classifier, "random_trees");
    EXPECT_EQ(d->model_round, 0);
    std::size_t right = 0;
    for (std::size_t k = 0; k < d->size(); ++k) right += d->human[k] == (test.labels[k] > 0);
    EXPECT_GT(double(right) / double(d->size()), 0.95);
    first = d->probability;
    EXPECT_EQ(h.metrics()["stage"]["rounds"][0]["trees"], 40);
  }
  const auto model = dir.path() / "run" / "models" / "stage" / "latest.json";
  o.output_dir.clear();
  StageHarness h("type: classifiers.random_trees\nparams: {model: " + model.string() + "}", o);
  h.push("features", features);
  h.run();
  EXPECT_EQ(h.output<Detections>("detections")->probability, first);

  // An SVM model is refused, and the forest refuses to be read as an SVM.
  const std::string m = error_of([&] { StageHarness s("type: classifiers.svm\nparams: {model: " + model.string() + "}", o); });
  EXPECT_NE(m.find("this is a random_trees model; use classifiers.random_trees"), std::string::npos) << m;
}

TEST(RandomTreesStage, ACorruptForestIsRefusedNamingTheFile) {
  ScratchDir dir;
  const auto f = dir.write("bad.json", R"({"format": "pnlidar.model/v1", "family": "random_trees", "signature": "s",
    "dimension": 1, "round": 0, "positives": 1, "negatives": 1, "scaling": {"min": [0], "max": [1]},
    "random_trees": {"trees": 3, "opencv_yaml": "%YAML:1.0\nnot: a forest\n"}})");
  const std::string m = error_of([&] { StageHarness h("type: classifiers.random_trees\nparams: {model: " + f.string() + "}"); });
  EXPECT_NE(m.find("model file '" + f.string() + "': random trees"), std::string::npos) << m;
}

TEST(RandomTreesStage, SwapsInTrainingRoundsLikeTheSvm) {
  classify::testing::PipelineOptions o;
  o.plugins = {PNLIDAR_CLASSIFIER_FIXTURE_DIR, PNLIDAR_CLASSIFIER_PLUGIN};
  o.feeder_params = "{frames: 6, rows: 8, publish_at: [0, 2]}";
  o.classifier_type = "classifiers.random_trees";
  o.classifier_params = "{trees: 20, model_lag: 1, threshold: 0.5, balance: subsample, save_models: false}";
  classify::testing::ClassifierPipeline p(o);
  std::vector<std::int64_t> rounds;
  while (auto d = p.next()) {
    rounds.push_back(d->model_round);
    for (std::size_t k = 0; d->has_model() && k < d->size(); ++k) EXPECT_EQ(d->human[k], k % 2 == 0);
  }
  EXPECT_EQ(rounds, (std::vector<std::int64_t>{-1, -1, 0, 0, 1, 1}));
}

}  // namespace
}  // namespace pnlidar
