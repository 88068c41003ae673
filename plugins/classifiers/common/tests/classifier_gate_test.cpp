// The shared classifier stage's acceptance gate: a model trained on a set that carries
// validation samples replaces the one in use only if it scores no worse on them.

#include <gtest/gtest.h>

#include <filesystem>

#include "centroid_pipeline.h"
#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/types/model.h"

namespace pnlidar {
namespace {

using classify::testing::ClassifierPipeline;
using classify::testing::PipelineOptions;
using classify::testing::rounds_per_frame;
using pnlidar::testing::ScratchDir;

// Rounds 0, 1, 2 published at frames 1, 4, 7; round 1's training labels all wrong.
PipelineOptions misled(const std::string& classifier = "{}", const std::string& validation = "10") {
  return classify::testing::centroid(
      "{frames: 11, publish_at: [1, 4, 7], mislabel_rounds: [1], validation: " + validation + "}", classifier);
}

TEST(ClassifierGate, AModelThatScoresWorseOnTheValidationSamplesIsNotUsedAndTheNextOneIs) {
  ScratchDir dir;
  PipelineOptions o = misled();
  o.output_dir = dir.path();
  ClassifierPipeline p(o);
  // Round 0 from frame 3; round 1 (misled) would have come at frame 6; round 2 at frame 9.
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 0, 0, 0, 2, 2}));
  p.executor().close();
  const auto m = p.executor().metrics()["classify"];
  EXPECT_EQ(m["rounds_rejected"], 1);
  ASSERT_EQ(m["rounds"].size(), 3u);
  const auto& refused = m["rounds"][1];
  EXPECT_EQ(refused["round"], 1);
  EXPECT_FALSE(refused["accepted"].get<bool>());
  EXPECT_TRUE(refused["used_from_frame"].is_null());
  EXPECT_EQ(refused["gate"]["reason"], "scores worse");
  EXPECT_LT(refused["gate"]["score_new"].get<double>(), refused["gate"]["score_old"].get<double>());
  EXPECT_EQ(refused["gate"]["round_in_use"], 0);
  EXPECT_EQ(refused["gate"]["validation_positives"], 10);
  EXPECT_TRUE(m["rounds"][0]["accepted"].get<bool>());
  EXPECT_EQ(m["rounds"][0]["gate"]["reason"], "no model in use");
  EXPECT_TRUE(m["rounds"][2]["accepted"].get<bool>());
  // The refused model is kept in its round file, but latest.json (what a resumed run starts
  // from) names only models that were used.
  const auto models = dir.path() / "models" / "classify";
  EXPECT_TRUE(std::filesystem::exists(models / "round_1.json"));
  EXPECT_EQ(pnlidar::testing::read_text(models / "latest.json"), pnlidar::testing::read_text(models / "round_2.json"));
}

TEST(ClassifierGate, EveryDecisionIsPublishedWithTheModelJudged) {
  PipelineOptions o = misled();
  o.extra_stages = "  - name: probe\n    type: test.gate_probe\n    inputs: {features: feed.features}\n";
  ClassifierPipeline p(o);
  while (p.next()) {
  }
  p.executor().close();
  EXPECT_EQ(p.executor().metrics()["probe"]["seen"], nlohmann::json::parse(R"([
      {"round": 0, "accepted": true, "candidate_round": 0},
      {"round": 1, "accepted": false, "candidate_round": 1},
      {"round": 2, "accepted": true, "candidate_round": 2}])"));
}

TEST(ClassifierGate, OffOrWithoutValidationSamplesEveryModelIsUsedAsInThePaper) {
  for (const auto& [classifier, validation] : {std::pair{"{gate: false}", "10"}, std::pair{"{}", "0"}}) {
    ClassifierPipeline p(misled(classifier, validation));
    EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 1, 1, 1, 2, 2}))
        << classifier << " validation " << validation;
    p.executor().close();
    EXPECT_EQ(p.executor().metrics()["classify"]["rounds_rejected"], 0);
  }
}

TEST(ClassifierGate, ATolerantGateUsesAModelThatScoresSlightlyWorse) {
  // Every model scores within 1 of every other on AP: a tolerance of 1 lets the misled one in.
  ClassifierPipeline p(misled("{gate_tolerance: 1}"));
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 1, 1, 1, 2, 2}));
}

TEST(ClassifierGate, ByLogLikelihoodItRefusesTheMisledModelToo) {
  // 0.05 nats of tolerance lets in round 2, whose log-likelihood is 0.01 below round 0's.
  PipelineOptions o = misled("{gate_score: log_likelihood, gate_tolerance: 0.05}");
  ClassifierPipeline p(o);
  EXPECT_EQ(rounds_per_frame(p), (std::vector<std::int64_t>{-1, -1, -1, 0, 0, 0, 0, 0, 0, 2, 2}));
  p.executor().close();
  const auto m = p.executor().metrics()["classify"];
  ASSERT_EQ(m["rounds"].size(), 3u);
  const auto& gate = m["rounds"][1]["gate"];
  EXPECT_EQ(gate["reason"], "scores worse");
  // Mean log P(true label): at most 0, and the misled model's far below the one in use.
  EXPECT_LE(gate["score_old"].get<double>(), 0.0);
  EXPECT_LT(gate["score_new"].get<double>(), gate["score_old"].get<double>());
}

}  // namespace
}  // namespace pnlidar
