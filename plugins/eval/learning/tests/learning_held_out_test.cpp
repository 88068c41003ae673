// eval.learning's held-out set: every round's model scored on the same frames, when the set is
// complete, the PR-curve files, and the refusals.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "learning_run.h"
#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar::learning_test {
namespace {

// Held-out frames 100 and 101: person A with its cluster and background, then person B with its
// cluster, background and an unclustered person. Feature 0 ranks the people first (AP 1),
// feature 1 last (AP 1/2).
void held_out_frames(LearningRun& run, std::vector<std::pair<std::string, Packet>> at_100 = {},
                     std::vector<std::pair<std::string, Packet>> at_101 = {}) {
  run.frame(detections(100, -1, {{4, 0, false, {0.9f, 0.1f}}, {2, 7, false, {0.2f, 0.8f}}}),
            truth(100, {object("pedestrian", 4, 0)}), std::move(at_100));
  run.frame(detections(101, -1, {{6, 2, false, {0.7f, 0.3f}}, {5, -6, false, {0.4f, 0.6f}}}),
            truth(101, {object("pedestrian", 6, 2), object("pedestrian", 9, 9)}), std::move(at_101));
}

TEST(LearningStage, EachRoundsModelIsScoredOnTheSameHeldOutFrames) {
  pnlidar::testing::ScratchDir out;
  LearningRun run("{test_sequence_range: [100, 101]}", out.path());
  // Round 0's model is published during the held-out frames: it is scored once they are all in.
  held_out_frames(run, {{"model_in", std::make_shared<FeatureModel>(0, 0)}});
  run.frame(detections(0, 0, {{4, 0, true}}), truth(0, scene()), {{"model_in", std::make_shared<FeatureModel>(1, 1)}});
  run.frame(detections(1, 1, {{4, 0, true}}), truth(1, scene()));
  const nlohmann::json m = run.metrics();

  const nlohmann::json& first = round_of(m, 0);
  EXPECT_DOUBLE_EQ(first["ap"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(first["f1"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(first["precision"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(first["recall"].get<double>(), 1.0);
  EXPECT_EQ(first["test"]["frames"], 2);
  EXPECT_EQ(first["test"]["complete"], true);
  EXPECT_EQ(first["model"]["family"], "test_feature");
  EXPECT_EQ(first["model"]["positives"], 10);
  const nlohmann::json& second = round_of(m, 1);
  EXPECT_DOUBLE_EQ(second["ap"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(second["f1"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(second["precision"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(second["recall"].get<double>(), 0.0);

  // The flat summary a sweep collects: the first scored round against the last one used.
  EXPECT_EQ(m["summary"]["initial_round"], 0);
  EXPECT_EQ(m["summary"]["final_round"], 1);
  EXPECT_DOUBLE_EQ(m["summary"]["initial_ap"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["summary"]["final_ap"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(m["summary"]["gain"].get<double>(), -0.5);

  EXPECT_EQ(m["test_set"]["frames"], 2);
  EXPECT_EQ(m["test_set"]["humans"], 2);  // the unclustered person is not scored
  EXPECT_EQ(m["test_set"]["fn_unclustered"], 1);
  EXPECT_EQ(m["test_set"]["candidates"], 4);
  EXPECT_EQ(m["test_set"]["complete"], true);
  EXPECT_EQ(m["scoring"]["models"], 2);
  // Held-out frames are not part of any round: no round -1 here.
  EXPECT_EQ(m["rounds"].size(), 2u);
  EXPECT_EQ(first["frames"], 1);

  std::ifstream csv(out / "learn_round_1_pr.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(),
            "recall,precision,threshold\n0.000000,0.000000,0.8\n0.000000,0.000000,0.6\n"
            "0.500000,0.333333,0.3\n1.000000,0.500000,0.1\n");
  EXPECT_TRUE(std::filesystem::exists(out / "learn_round_0_pr.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "learn_round_-1_pr.csv"));
}

TEST(LearningStage, AnAnnouncedPlanTellsWhenTheHeldOutSetIsComplete) {
  // Segments: 100 to 102 held out, then 0 to 4. The model seen at 101 waits for 102.
  LearningRun run("{test_sequence_range: [100, -1]}", {}, {{"segments", {{100, 3, 1}, {0, 5, 1}}}});
  held_out_frames(run, {{"model_in", std::make_shared<FeatureModel>(0, 0)}});
  run.frame(detections(102, -1, {{3, 3, false, {0.05f, 0.05f}}}), truth(102, {}));
  run.frame(detections(0, 0, {}), truth(0, {}));
  const nlohmann::json m = run.metrics();
  EXPECT_EQ(m["test_set"]["expected_frames"], 3);
  EXPECT_EQ(round_of(m, 0)["test"]["frames"], 3);
  EXPECT_EQ(round_of(m, 0)["test"]["complete"], true);
  EXPECT_EQ(m["test_set"]["candidates"], 5);
}

TEST(LearningStage, WithoutAPlanTheHeldOutSetEndsAtTheFirstFrameAfterIt) {
  LearningRun run("{test_sequence_range: [100, -1]}");
  held_out_frames(run, {{"model_in", std::make_shared<FeatureModel>(0, 0)}});
  run.frame(detections(0, 0, {}), truth(0, {}));
  // Held out by its number, but after the set was used: left out.
  run.frame(detections(150, 0, {{4, 0, true, {0.9f, 0.1f}}}), truth(150, scene()));
  const nlohmann::json m = run.metrics();
  EXPECT_EQ(round_of(m, 0)["test"]["frames"], 2);
  EXPECT_EQ(m["test_set"]["late_frames"], 1);
  EXPECT_EQ(m["test_set"]["frames"], 2);
}

TEST(LearningStage, AModelWaitingForAnIncompleteSetIsScoredAtClose) {
  LearningRun run("{test_sequence_range: [100, 200]}");
  held_out_frames(run, {{"model_in", std::make_shared<FeatureModel>(0, 1)}});
  const nlohmann::json m = run.metrics();
  EXPECT_DOUBLE_EQ(round_of(m, 0)["ap"].get<double>(), 0.5);
  EXPECT_EQ(round_of(m, 0)["test"]["complete"], false);
  EXPECT_EQ(m["test_set"]["complete"], false);
}

TEST(LearningStage, HeldOutFramesCountInRoundsOnlyWhenAskedAndSamplesOnThemAreFlagged) {
  for (bool count : {false, true}) {
    LearningRun run(std::string("{test_sequence_range: [100, 101], count_test_frames: ") +
                    (count ? "true}" : "false}"));
    held_out_frames(run, {}, {{"p", samples(101, +1, {{100, 0, {0.9f, 0.1f}}})}});
    const nlohmann::json m = run.metrics();
    const nlohmann::json& r = round_of(m, -1);
    EXPECT_EQ(r["frames"], count ? 2 : 0);
    EXPECT_EQ(r["beta"], count ? 2 : 0);
    EXPECT_EQ(r["p_true"], 1);  // their labels are kept either way
    EXPECT_EQ(m["samples_on_test_frames"], 1);
  }
}

std::string run_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(LearningStage, RefusesAModelForOtherRowsAndMismatchedInputs) {
  const std::string dim = run_error([] {
    LearningRun run("{test_sequence_range: [100, 101]}");
    held_out_frames(run, {{"model_in", std::make_shared<FeatureModel>(0, 0, 3)}});
  });
  EXPECT_NE(dim.find("round 0 takes rows of dimension 3"), std::string::npos) << dim;
  const std::string seq = run_error([] {
    LearningRun run("{}");
    run.frame(detections(4, 0, {}), truth(5, {}));
  });
  EXPECT_NE(seq.find("detections of scan 4 arrived with the truth of scan 5"), std::string::npos) << seq;
  const std::string plan = run_error([] {
    LearningRun run("{test_sequence_range: [50, 60]}", {}, {{"segments", {{0, 10, 1}}}});
  });
  EXPECT_NE(plan.find("none of the frames the source announced"), std::string::npos) << plan;
}

}  // namespace
}  // namespace pnlidar::learning_test
