// The shared classifier stage (ports, training rounds, model swap, files, signatures),
// exercised through a trivial family (classifiers.test_centroid) in a two-stage pipeline.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "centroid_pipeline.h"
#include "pnlidar/testing/scratch_dir.h"
#include "samples_file.h"

namespace pnlidar {
namespace {

using classify::testing::centroid;
using classify::testing::ClassifierPipeline;
using classify::testing::error_of;
using classify::testing::PipelineOptions;
using classify::testing::rounds_per_frame;
using classify::testing::write_samples_file;
using pnlidar::testing::ScratchDir;

TEST(ClassifierStage, WithoutAModelEveryRowIsNaNAndNotHuman) {
  ClassifierPipeline p(centroid("{frames: 2, rows: 5}"));
  auto d = p.next();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->model_round, -1);
  EXPECT_FALSE(d->has_model());
  EXPECT_EQ(d->classifier, "test_centroid");
  EXPECT_FLOAT_EQ(d->threshold, 0.5f);
  ASSERT_EQ(d->size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_TRUE(std::isnan(d->probability[k]));
    EXPECT_EQ(d->human[k], 0);
  }
  const auto features = payload_cast<FeatureMatrix>(p.executor().stream("feed.features"));
  EXPECT_EQ(d->features, features);
  EXPECT_EQ(d->header.sequence, 0u);
}

TEST(ClassifierStage, DeterministicRunsSwapTheModelInExactlyModelLagFramesAfterTheSetAppears) {
  // Published in frame 2, the set is visible from frame 3; with a lag of 3 its model is
  // used from frame 6, although training takes longer than a frame.
  ClassifierPipeline p(centroid("{frames: 9, publish_at: [2]}", "{model_lag: 3, train_delay_ms: 40}"));
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, -1, -1, -1, 0, 0, 0}));
}

TEST(ClassifierStage, ALagOfZeroUsesTheModelInTheFrameTheSetAppears) {
  ClassifierPipeline p(centroid("{frames: 5, publish_at: [1]}", "{model_lag: 0}"));
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, 0, 0, 0}));
}

TEST(ClassifierStage, RoundsFollowEachOtherAndTheTrainedModelSeparatesTheClasses) {
  ClassifierPipeline p(centroid("{frames: 8, rows: 8, publish_at: [1, 4], negative_ratio: 3}"));
  std::vector<std::int64_t> rounds;
  while (auto d = p.next()) {
    rounds.push_back(d->model_round);
    if (!d->has_model()) continue;
    for (std::size_t k = 0; k < d->size(); ++k) {
      EXPECT_EQ(d->human[k], k % 2 == 0) << "frame " << rounds.size() - 1 << " row " << k << " p "
                                          << d->probability[k];
      EXPECT_EQ(d->human[k], d->probability[k] > 0.5f);
    }
  }
  EXPECT_EQ(rounds, (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 1, 1}));
  p.executor().close();
  const auto m = p.executor().metrics()["classify"];
  EXPECT_EQ(m["kind"], "classifier");
  EXPECT_EQ(m["family"], "test_centroid");
  EXPECT_EQ(m["model_source"], "training_set");
  EXPECT_EQ(m["rounds_trained"], 2);
  ASSERT_EQ(m["rounds"].size(), 2u);
  EXPECT_EQ(m["rounds"][0]["round"], 0);
  EXPECT_EQ(m["rounds"][0]["used_from_frame"], 3);
  EXPECT_EQ(m["rounds"][1]["used_from_frame"], 6);
  // Balanced 1:1 by subsampling the three times more numerous negatives.
  EXPECT_EQ(m["rounds"][1]["positives"], 40);
  EXPECT_EQ(m["rounds"][1]["negatives"], 40);
  EXPECT_EQ(m["rounds"][1]["available_negatives"], 120);
  EXPECT_EQ(m["rounds"][1]["balance"], "subsample");
  EXPECT_TRUE(m["rounds"][1]["train_ms"].is_number());
  EXPECT_EQ(m["frames"], 8);
  EXPECT_EQ(m["frames_without_model"], 3);
}

TEST(ClassifierStage, BalanceNoneTrainsOnEverySample) {
  ClassifierPipeline p(centroid("{frames: 4, publish_at: [0], negative_ratio: 3}", "{balance: none}"));
  rounds_per_frame(p);
  p.executor().close();
  const auto r = p.executor().metrics()["classify"]["rounds"][0];
  EXPECT_EQ(r["positives"], 40);
  EXPECT_EQ(r["negatives"], 120);
}

TEST(ClassifierStage, TheThresholdDecides) {
  ClassifierPipeline p(centroid("{frames: 4, rows: 40, publish_at: [0], separation: 1.5}", "{threshold: 0.8}"));
  std::size_t humans = 0, above_half = 0;
  while (auto d = p.next()) {
    EXPECT_FLOAT_EQ(d->threshold, 0.8f);
    for (std::size_t k = 0; d->has_model() && k < d->size(); ++k) {
      EXPECT_EQ(d->human[k], d->probability[k] > 0.8f);
      humans += d->human[k];
      above_half += d->probability[k] > 0.5f;
    }
  }
  EXPECT_LT(humans, above_half);  // overlapping classes: some rows fall between 0.5 and 0.8
}

TEST(ClassifierStage, FramesKeepFlowingWhileTrainingAndTheModelArrivesWhenReady) {
  PipelineOptions o = centroid("{frames: 100000, publish_at: [0]}", "{train_delay_ms: 300}");
  o.deterministic = false;
  ClassifierPipeline p(o);
  std::vector<std::int64_t> rounds;
  for (int i = 0; i < 20000; ++i) {
    auto d = p.next();
    ASSERT_TRUE(d);
    rounds.push_back(d->model_round);
    if (d->has_model()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(rounds.back(), 0) << "no model after " << rounds.size() << " frames";
  // Seen at frame 1, done no earlier than 300 ms later: frames ran meanwhile without a model.
  EXPECT_GT(rounds.size(), 2u);
  for (std::size_t i = 0; i + 1 < rounds.size(); ++i) EXPECT_EQ(rounds[i], -1);
}

TEST(ClassifierStage, AFailedTrainingKeepsTheCurrentModelAndIsReported) {
  ClassifierPipeline p(centroid("{frames: 8, publish_at: [1, 3]}", "{fail_round: 1}"));
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 0, 0}));
  p.executor().close();
  const auto m = p.executor().metrics()["classify"];
  EXPECT_EQ(m["rounds_trained"], 1);
  ASSERT_EQ(m["failed"].size(), 1u);
  EXPECT_EQ(m["failed"][0]["round"], 1);
  EXPECT_NE(m["failed"][0]["reason"].get<std::string>().find("made to fail in round 1"), std::string::npos)
      << m["failed"][0]["reason"];
  EXPECT_EQ(m["current_round"], 0);
}

TEST(ClassifierStage, EveryModelIsSavedAndLatestIsTheNewest) {
  ScratchDir dir;
  PipelineOptions o = centroid("{frames: 8, publish_at: [1, 3]}");
  o.output_dir = dir.path();
  std::vector<float> round1_frame7;
  {
    ClassifierPipeline p(o);
    while (auto d = p.next())
      if (d->header.sequence == 7) round1_frame7 = d->probability;
  }
  const auto models = dir.path() / "models" / "classify";
  ASSERT_TRUE(std::filesystem::exists(models / "round_0.json"));
  ASSERT_TRUE(std::filesystem::exists(models / "round_1.json"));
  EXPECT_EQ(pnlidar::testing::read_text(models / "latest.json"), pnlidar::testing::read_text(models / "round_1.json"));
  const auto saved = nlohmann::json::parse(pnlidar::testing::read_text(models / "latest.json"));
  EXPECT_EQ(saved["format"], "pnlidar.model/v1");
  EXPECT_EQ(saved["family"], "test_centroid");
  EXPECT_EQ(saved["signature"], "test.features/1");
  EXPECT_EQ(saved["round"], 1);

  // The saved model, loaded, scores the same rows identically from the first frame.
  PipelineOptions again = centroid("{frames: 8}", "{model: " + (models / "latest.json").string() + "}");
  ClassifierPipeline q(again);
  std::vector<std::int64_t> rounds;
  while (auto d = q.next()) {
    rounds.push_back(d->model_round);
    if (d->header.sequence == 7) EXPECT_EQ(d->probability, round1_frame7);
  }
  EXPECT_EQ(rounds, std::vector<std::int64_t>(8, 1));
  q.executor().close();
  EXPECT_EQ(q.executor().metrics()["classify"]["model_source"], "file:" + (models / "latest.json").string());
}

TEST(ClassifierStage, CloseFinishesARunningTrainingSoItsModelIsSaved) {
  ScratchDir dir;
  // Seen at frame 9, due at frame 10: the run ends first, with the training still going.
  PipelineOptions o = centroid("{frames: 10, publish_at: [8]}", "{train_delay_ms: 200}");
  o.output_dir = dir.path();
  ClassifierPipeline p(o);
  EXPECT_EQ(rounds_per_frame(p), std::vector<std::int64_t>(10, -1));
  p.executor().close();
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "models" / "classify" / "round_0.json"));
  const auto m = p.executor().metrics()["classify"];
  ASSERT_EQ(m["rounds"].size(), 1u);
  EXPECT_TRUE(m["rounds"][0]["used_from_frame"].is_null());
}

TEST(ClassifierStage, PublishesEveryModelForOtherStages) {
  PipelineOptions o = centroid("{frames: 6, rows: 4, publish_at: [1]}");
  o.extra_stages = "  - name: probe\n    type: test.model_probe\n    inputs: {features: feed.features}\n";
  ClassifierPipeline p(o);
  std::vector<std::int64_t> probe_rounds;
  while (auto d = p.next()) {
    auto seen = payload_cast<Detections>(p.executor().stream("probe.detections"));
    ASSERT_TRUE(seen);
    probe_rounds.push_back(seen->model_round);
    if (seen->model_round == 0) EXPECT_EQ(seen->probability, d->probability);
  }
  // Swapped in at frame 3, published then: every reader sees it from the next frame.
  EXPECT_EQ(probe_rounds, (std::vector<std::int64_t>{-1, -1, -1, -1, 0, 0}));
}

TEST(ClassifierStage, ATrainingSetOfAnotherFeatureSetIsRefusedNamingBoth) {
  ClassifierPipeline p(centroid("{frames: 4, publish_at: [0], training_signature: other.features/2}"));
  p.next();
  const std::string m = error_of([&] { p.next(); });
  EXPECT_NE(m.find("'other.features/2'"), std::string::npos) << m;
  EXPECT_NE(m.find("'test.features/1'"), std::string::npos) << m;
}

std::filesystem::path train_and_save(const ScratchDir& dir, const std::string& signature) {
  PipelineOptions o = centroid("{frames: 3, publish_at: [0], signature: " + signature + "}");
  o.output_dir = dir.path();
  ClassifierPipeline p(o);
  rounds_per_frame(p);
  p.executor().close();
  return dir.path() / "models" / "classify" / "latest.json";
}

TEST(ClassifierStage, AModelForOtherFeaturesIsRefusedAtOpenWhenTheInputWasAnnounced) {
  ScratchDir dir;
  const auto model = train_and_save(dir, "other.features/2");
  ClassifierPipeline p(centroid("{frames: 3}", "{model: " + model.string() + "}"));
  const std::string m = error_of([&] { p.executor().open(); });
  EXPECT_NE(m.find("open failed"), std::string::npos) << m;
  EXPECT_NE(m.find("'other.features/2'"), std::string::npos) << m;
  EXPECT_NE(m.find("'test.features/1'"), std::string::npos) << m;
}

TEST(ClassifierStage, AModelForOtherFeaturesIsRefusedAtTheFirstFrameWhenNothingWasAnnounced) {
  ScratchDir dir;
  const auto model = train_and_save(dir, "other.features/2");
  ClassifierPipeline p(centroid("{frames: 3, announce: false}", "{model: " + model.string() + "}"));
  p.executor().open();
  const std::string m = error_of([&] { p.next(); });
  EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
  EXPECT_NE(m.find("'other.features/2'"), std::string::npos) << m;
  EXPECT_NE(m.find("'test.features/1'"), std::string::npos) << m;
}

TEST(ClassifierStage, TrainsOnALibsvmSamplesFileAtOpen) {
  ScratchDir dir;
  // Class +1 around (2, 2, 2, 2), class -1 around (-2, ...), as the feeder's rows.
  classify::testing::Samples rows;
  rows.dimension = 4;
  for (int i = 0; i < 20; ++i) {
    const int label = i % 2 ? -1 : 1;
    for (int j = 0; j < 4; ++j) rows.values.push_back(float(label * 2 + 0.1 * ((i * 7 + j * 3) % 5 - 2)));
    rows.labels.push_back(std::int8_t(label));
  }
  const auto file = write_samples_file(dir, "train.txt", "test.features/1", rows);
  ClassifierPipeline p(centroid("{frames: 2, rows: 6}", "{training_samples: " + file.string() + "}"));
  auto d = p.next();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->model_round, 0);
  for (std::size_t k = 0; k < d->size(); ++k) EXPECT_EQ(d->human[k], k % 2 == 0);
  p.executor().close();
  const auto m = p.executor().metrics()["classify"];
  EXPECT_EQ(m["model_source"], "training_samples:" + file.string());
  EXPECT_EQ(m["rounds"][0]["used_from_frame"], 0);

  write_samples_file(dir, "train.txt", "other.features/2", rows);
  ClassifierPipeline q(centroid("{frames: 2}", "{training_samples: " + file.string() + "}"));
  const std::string refused = error_of([&] { q.executor().open(); });
  EXPECT_NE(refused.find("params.training_samples"), std::string::npos) << refused;
  EXPECT_NE(refused.find("'other.features/2'"), std::string::npos) << refused;
}

TEST(ClassifierStage, ABadTrainingSamplesFileFailsOpenNamingItsLine) {
  ScratchDir dir;
  const auto file = dir.write("train.txt", "+1 1:2 2:2 3:2 4:2\n-1 1:-2 5:-2\n");
  auto open_error = [&] {
    ClassifierPipeline p(centroid("{frames: 1}", "{training_samples: " + file.string() + "}"));
    return error_of([&] { p.executor().open(); });
  };
  const std::string no_sidecar = open_error();
  EXPECT_NE(no_sidecar.find("params.training_samples"), std::string::npos) << no_sidecar;
  EXPECT_NE(no_sidecar.find(file.string() + ".json: cannot open the sidecar"), std::string::npos) << no_sidecar;
  dir.write("train.txt.json", R"({"signature": "test.features/1", "dimension": 4})");
  const std::string bad_row = open_error();
  EXPECT_NE(bad_row.find(file.string() + ":2: feature index 5 is outside 1..4"), std::string::npos) << bad_row;
}

TEST(ClassifierStage, ModelAndTrainingSamplesTogetherFailValidation) {
  const std::string m = error_of([] { ClassifierPipeline p(centroid("{}", "{model: a.json, training_samples: b.txt}")); });
  EXPECT_NE(m.find("not both"), std::string::npos) << m;
}

// Runs a pipeline to its end and returns the model round of every frame and the metrics.
std::pair<std::vector<std::int64_t>, nlohmann::json> run_to_end(const PipelineOptions& o) {
  ClassifierPipeline p(o);
  auto rounds = rounds_per_frame(p);
  p.executor().close();
  return {rounds, p.executor().metrics()["classify"]};
}

TEST(ClassifierStage, AResumedRunStartsFromTheLatestModelAndTrainsOnlyLaterRounds) {
  ScratchDir dir;
  PipelineOptions first = centroid("{frames: 8, publish_at: [1, 3]}");
  first.output_dir = dir.path();
  run_to_end(first);
  const auto models = dir.path() / "models" / "classify";
  const std::string round1 = pnlidar::testing::read_text(models / "round_1.json");

  // The learner's rounds 0 and 1 again (as a learner that does not resume would give them), then 2.
  PipelineOptions again = centroid("{frames: 8, publish_at: [1, 3, 5]}");
  again.output_dir = dir.path();
  again.resume = true;
  const auto [rounds, m] = run_to_end(again);
  // A model from the first frame: no frame goes without one after a resume.
  EXPECT_EQ(rounds, (std::vector<std::int64_t>{1, 1, 1, 1, 1, 1, 1, 2}));
  EXPECT_EQ(m["resumed_from_round"], 1);
  EXPECT_EQ(m["skipped_rounds"], nlohmann::json::parse("[0, 1]"));
  EXPECT_EQ(m["frames_without_model"], 0);
  EXPECT_EQ(m["rounds_trained"], 1);
  EXPECT_EQ(m["rounds"][0]["round"], 2);
  EXPECT_EQ(pnlidar::testing::read_text(models / "round_1.json"), round1);  // left as it was
  EXPECT_EQ(pnlidar::testing::read_text(models / "latest.json"), pnlidar::testing::read_text(models / "round_2.json"));

  // Without --resume the same folder starts afresh: the earlier models are gone, none is used.
  PipelineOptions fresh = centroid("{frames: 3}");
  fresh.output_dir = dir.path();
  const auto [fresh_rounds, fm] = run_to_end(fresh);
  EXPECT_EQ(fresh_rounds, std::vector<std::int64_t>(3, -1));
  EXPECT_TRUE(fm["resumed_from_round"].is_null());
  EXPECT_FALSE(std::filesystem::exists(models / "latest.json"));
  EXPECT_FALSE(std::filesystem::exists(models / "round_1.json"));
}

TEST(ClassifierStage, ResumingWithoutASavedModelOpensAsUsualAndABadOneIsRefused) {
  ScratchDir dir;
  PipelineOptions o = centroid("{frames: 4, publish_at: [0]}");
  o.output_dir = dir.path();
  o.resume = true;
  const auto [rounds, m] = run_to_end(o);  // nothing saved before: an ordinary first run
  EXPECT_EQ(rounds, (std::vector<std::int64_t>{-1, -1, 0, 0}));
  EXPECT_TRUE(m["resumed_from_round"].is_null());

  const auto latest = dir.path() / "models" / "classify" / "latest.json";
  auto saved = nlohmann::json::parse(pnlidar::testing::read_text(latest));
  saved["family"] = "svm";
  dir.write("models/classify/latest.json", saved.dump());
  std::string refused = error_of([&] { ClassifierPipeline(o).executor().open(); });
  EXPECT_NE(refused.find("resuming: "), std::string::npos) << refused;
  EXPECT_NE(refused.find(latest.string()), std::string::npos) << refused;
  EXPECT_NE(refused.find("use classifiers.svm"), std::string::npos) << refused;
  dir.write("models/classify/latest.json", R"({"format": "pnlidar.model/v1", )");  // cut short
  refused = error_of([&] { ClassifierPipeline(o).executor().open(); });
  EXPECT_NE(refused.find(latest.string()), std::string::npos) << refused;
  // A model of other features is refused before any frame, as a `model` file would be.
  saved["family"] = "test_centroid";
  saved["signature"] = "other.features/2";
  dir.write("models/classify/latest.json", saved.dump());
  refused = error_of([&] { ClassifierPipeline(o).executor().open(); });
  EXPECT_NE(refused.find("the model to resume from, " + latest.string() + " was made for features 'other.features/2'"),
            std::string::npos)
      << refused;
}

TEST(ClassifierStage, ResetReturnsToTheModelItOpenedWith) {
  ClassifierPipeline p(centroid("{frames: 8, publish_at: [0]}"));
  for (int i = 0; i < 3; ++i) p.next();
  EXPECT_EQ(p.next()->model_round, 0);
  p.executor().reset();
  EXPECT_EQ(p.next()->model_round, -1);
}

}  // namespace
}  // namespace pnlidar
