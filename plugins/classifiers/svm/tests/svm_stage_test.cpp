// classifiers.svm as a stage: training at open, loading, refusals, rounds in a pipeline.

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

constexpr const char* kSignature = "test.blobs/1";

// A samples file of 10-D blobs and the FeatureMatrix of another draw from them.
struct Data {
  ScratchDir dir;
  std::filesystem::path samples;
  std::shared_ptr<FeatureMatrix> features = std::make_shared<FeatureMatrix>();
  std::vector<std::int8_t> truth;

  Data() {
    const auto train = classify::testing::gaussian_blobs(60, 60, 10, 5.0, 1);
    samples = classify::testing::write_samples_file(dir, "train.txt", kSignature, train);
    const auto test = classify::testing::gaussian_blobs(50, 50, 10, 5.0, 2);
    features->signature = kSignature;
    features->dimension = 10;
    features->values = test.values;
    features->header.sequence = 4;
    truth = test.labels;
  }
};

StageHarnessOptions announced(const std::string& signature, std::filesystem::path output = {}) {
  StageHarnessOptions o;
  o.input_descriptions = {{"features", {{"signature", signature}, {"dimension", 10}}}};
  o.output_dir = std::move(output);
  return o;
}

double accuracy(const Detections& d, const std::vector<std::int8_t>& truth) {
  std::size_t right = 0;
  for (std::size_t k = 0; k < d.size(); ++k) right += d.human[k] == (truth[k] > 0);
  return double(right) / double(d.size());
}

// An announcement is checked in one place (FeatureSetDescription); a malformed one is an
// error at open that names the port.
TEST(SvmStage, RefusesAMalformedAnnouncementOfItsFeatures) {
  StageHarnessOptions o;
  o.input_descriptions = {{"features", {{"signature", kSignature}, {"dimension", 0}}}};
  try {
    StageHarness h("type: classifiers.svm\nparams: {}", o);
    FAIL() << "the stage opened";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("input 'features': its producer announced a malformed feature set: "
                                         "'dimension' = 0; must be at least 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(SvmStage, TrainsOnTrainingSamplesAtOpen) {
  Data data;
  StageHarness h("type: classifiers.svm\nparams: {training_samples: " + data.samples.string() + "}",
                 announced(kSignature));
  h.push("features", data.features);
  h.run();
  auto d = h.output<Detections>("detections");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->classifier, "svm");
  EXPECT_EQ(d->model_round, 0);
  EXPECT_EQ(d->header.sequence, 4u);
  EXPECT_GT(accuracy(*d, data.truth), 0.95);
  const auto m = h.metrics()["stage"];
  EXPECT_EQ(m["rounds"][0]["C"], 8.0);
  EXPECT_EQ(m["rounds"][0]["gamma"], 0.02);
  EXPECT_GT(m["rounds"][0]["support_vectors"].get<int>(), 0);
  EXPECT_EQ(m["rounds"][0]["grid_search"], false);
}

TEST(SvmStage, RefusesSamplesOfAnotherFeatureSetAtOpenNamingBoth) {
  Data data;
  const std::string m = error_of([&] {
    StageHarness h("type: classifiers.svm\nparams: {training_samples: " + data.samples.string() + "}",
                   announced("pnlidar.features/1:f1,f2"));
  });
  EXPECT_NE(m.find("'test.blobs/1'"), std::string::npos) << m;
  EXPECT_NE(m.find("'pnlidar.features/1:f1,f2'"), std::string::npos) << m;
  EXPECT_NE(m.find("params.training_samples"), std::string::npos) << m;
}

TEST(SvmStage, LoadsASavedModelThatGivesTheSamePredictions) {
  Data data;
  std::vector<float> first;
  {
    StageHarness h("type: classifiers.svm\nparams: {training_samples: " + data.samples.string() + "}",
                   announced(kSignature, data.dir.path() / "run"));
    h.push("features", data.features);
    h.run();
    first = h.output<Detections>("detections")->probability;
  }
  const auto model = data.dir.path() / "run" / "models" / "stage" / "round_0.json";
  ASSERT_TRUE(std::filesystem::exists(model));
  StageHarness h("type: classifiers.svm\nparams: {model: " + model.string() + "}", announced(kSignature));
  h.push("features", data.features);
  h.run();
  auto d = h.output<Detections>("detections");
  EXPECT_EQ(d->model_round, 0);
  EXPECT_EQ(d->probability, first);
}

TEST(SvmStage, RefusesBrokenOrForeignModelFilesNamingTheFile) {
  Data data;
  const auto truncated = data.dir.write("cut.json", R"({"format": "pnlidar.model/v1", "family": "svm", "sig)");
  std::string m = error_of([&] { StageHarness h("type: classifiers.svm\nparams: {model: " + truncated.string() + "}"); });
  EXPECT_NE(m.find("model file '" + truncated.string() + "': not valid JSON"), std::string::npos) << m;
  EXPECT_NE(m.find("at byte"), std::string::npos) << m;
  const auto forest = data.dir.write("forest.json", R"({"format": "pnlidar.model/v1", "family": "random_trees"})");
  m = error_of([&] { StageHarness h("type: classifiers.svm\nparams: {model: " + forest.string() + "}"); });
  EXPECT_NE(m.find("this is a random_trees model; use classifiers.random_trees"), std::string::npos) << m;
}

classify::testing::PipelineOptions svm_pipeline(const std::string& feeder, const std::string& params) {
  classify::testing::PipelineOptions o;
  o.plugins = {PNLIDAR_CLASSIFIER_FIXTURE_DIR, PNLIDAR_CLASSIFIER_PLUGIN};
  o.feeder_params = feeder;
  o.classifier_type = "classifiers.svm";
  o.classifier_params = params;
  return o;
}

TEST(SvmStage, ATrainingSetRoundIsUsedFromTheFrameFixedInAdvance) {
  classify::testing::ClassifierPipeline p(
      svm_pipeline("{frames: 7, rows: 10, dimension: 8, publish_at: [1], negative_ratio: 2}", "{model_lag: 2}"));
  std::vector<std::int64_t> rounds;
  while (auto d = p.next()) {
    rounds.push_back(d->model_round);
    for (std::size_t k = 0; d->has_model() && k < d->size(); ++k) EXPECT_EQ(d->human[k], k % 2 == 0);
  }
  EXPECT_EQ(rounds, (std::vector<std::int64_t>{-1, -1, -1, -1, 0, 0, 0}));
  p.executor().close();
  const auto r = p.executor().metrics()["classify"]["rounds"][0];
  EXPECT_EQ(r["positives"], 40);
  EXPECT_EQ(r["negatives"], 40);
  EXPECT_EQ(r["used_from_frame"], 4);
}

TEST(SvmStage, GridSearchChoosesCAndGammaAtEachRound) {
  classify::testing::ClassifierPipeline p(svm_pipeline(
      "{frames: 3, dimension: 3, publish_at: [0], samples: 30, separation: 3}",
      "{grid_search: true, grid_log2_c: [-1, 3, 2], grid_log2_gamma: [-3, -7, -2], grid_folds: 3}"));
  while (p.next()) {
  }
  p.executor().close();
  const auto r = p.executor().metrics()["classify"]["rounds"][0];
  EXPECT_EQ(r["grid_search"], true);
  EXPECT_EQ(r["grid_cells"], 9);
  EXPECT_EQ(r["cv_folds"], 3);
  EXPECT_GT(r["cv_accuracy"].get<double>(), 0.8);
  const double log2c = std::log2(r["C"].get<double>()), log2g = std::log2(r["gamma"].get<double>());
  EXPECT_TRUE(log2c == -1 || log2c == 1 || log2c == 3) << r;
  EXPECT_TRUE(log2g == -3 || log2g == -5 || log2g == -7) << r;
}

TEST(SvmStage, TooFewSamplesForTheGridKeepTheGivenCAndGamma) {
  classify::testing::ClassifierPipeline p(svm_pipeline(
      "{frames: 3, dimension: 3, publish_at: [0], samples: 30, separation: 3}",
      "{grid_search: true, grid_min_samples: 1000, C: 2, gamma: 0.25, grid_log2_c: [-1, 3, 2], "
      "grid_log2_gamma: [-3, -7, -2]}"));
  while (p.next()) {
  }
  p.executor().close();
  const auto r = p.executor().metrics()["classify"]["rounds"][0];
  EXPECT_EQ(r["grid_search"], false) << r;
  EXPECT_NE(r["grid_skipped"].get<std::string>().find("below grid_min_samples"), std::string::npos) << r;
  EXPECT_EQ(r["C"], 2.0);
  EXPECT_EQ(r["gamma"], 0.25);
}

TEST(SvmStage, AnEmptyGridFailsValidation) {
  const auto d = StageHarness::validate("type: classifiers.svm\nparams: {grid_log2_c: [0, 10, -1]}");
  EXPECT_NE(d.str().find("the grid would be empty"), std::string::npos) << d.str();
}

}  // namespace
}  // namespace pnlidar
