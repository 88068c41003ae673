// eval.learning per round: the classifier's errors, the experts' samples checked against the
// truth, eq. (15) and the eigenvalues of eq. (14); training-set counts; validation.

#include <gtest/gtest.h>

#include <cmath>

#include "learning_run.h"
#include "pnlidar/testing/scratch_dir.h"
#include "pnlidar/testing/stage_harness.h"

namespace pnlidar::learning_test {
namespace {

// Round 0, frames 0 and 1:
//   frame 0: A called human (TP), B not (FN), background called human (FP), background not;
//   frame 1: A not (FN), three background clusters called human (FP).
//   alpha 4, beta 2. In frame 1: P samples (0,1) true; N samples (0,2) (1,1) (1,3) true.
//   P+ = 1, R+ = 1/2, P- = 1, R- = 3/4: M diagonal, lambda1 = 1/4, lambda2 = 1/2.
// Round 1, frames 2 and 3:
//   frame 2: A not (FN), B not (FN), two background called human (FP), G called human (ambiguous);
//   frame 3: A called human (TP), background not, B not (FN).
//   alpha 2, beta 3. In frame 3: P (2,0) (2,1) true, (2,2) false, (2,4) ambiguous; N (2,3)
//   (3,1) true, (3,2) false, (99,0) forgotten, (3,7) no such cluster.
//   P+ = 2/3, R+ = 2/3, P- = 2/3, R- = 1: M = [[0, 1/3], [1/2, 1/3]], eigenvalues (1 -+ sqrt 7) / 6.
nlohmann::json two_rounds(const std::string& params) {
  LearningRun run(params);
  run.frame(detections(0, 0, {{4, 0, true}, {6, 2, false}, {2, 7, true}, {5, -6, false}}), truth(0, scene()));
  run.frame(detections(1, 0, {{4, 0, false}, {2, 7, true}, {8, 8, false}, {-3, 3, true}, {0, -4, true}}),
            truth(1, scene()), {{"p", samples(1, +1, {{0, 1}})}, {"n", samples(1, -1, {{0, 2}, {1, 1}, {1, 3}})}});
  run.frame(detections(2, 1, {{4, 0, false}, {6, 2, false}, {2, 7, true}, {5, -6, true}, {10, -5, true}}),
            truth(2, scene()));
  run.frame(detections(3, 1, {{4, 0, true}, {2, 7, false}, {6, 2, false}}), truth(3, scene()),
            {{"p", samples(3, +1, {{2, 0}, {2, 1}, {2, 2}, {2, 4}})},
             {"n", samples(3, -1, {{2, 3}, {3, 1}, {3, 2}, {99, 0}, {3, 7}})}});
  return run.metrics();
}

TEST(LearningStage, PreciseExpertsGiveTheDiagonalCase) {
  const nlohmann::json m = two_rounds("{}");
  EXPECT_EQ(m["kind"], "learning");
  const nlohmann::json& r = round_of(m, 0);
  EXPECT_EQ(r["from_sequence"], 0);
  EXPECT_EQ(r["frames"], 2);
  EXPECT_EQ(r["clusters"], 9);
  EXPECT_EQ(r["alpha"], 4);
  EXPECT_EQ(r["beta"], 2);
  EXPECT_EQ(r["p_samples"], 1);
  EXPECT_EQ(r["n_samples"], 3);
  EXPECT_DOUBLE_EQ(r["p_precision"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["p_recall"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r["n_precision"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["n_recall"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(r["lambda1"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(r["lambda2"].get<double>(), 0.5);
  EXPECT_EQ(r["stable"], true);
  EXPECT_EQ(r["p_corrections"], 1);
  EXPECT_EQ(r["n_corrections"], 3);
  EXPECT_TRUE(r["ap"].is_null());  // no held-out set
}

TEST(LearningStage, ImpreciseExpertsGiveTheEigenvaluesOfTheFullMatrix) {
  const nlohmann::json m = two_rounds("{}");
  const nlohmann::json& r = round_of(m, 1);
  EXPECT_EQ(r["from_sequence"], 2);
  EXPECT_EQ(r["alpha"], 2);
  EXPECT_EQ(r["beta"], 3);
  EXPECT_EQ(r["ambiguous_clusters"], 1);
  EXPECT_EQ(r["p_true"], 2);
  EXPECT_EQ(r["p_false"], 1);
  EXPECT_EQ(r["ambiguous_samples"], 1);
  EXPECT_EQ(r["n_true"], 2);
  EXPECT_EQ(r["n_false"], 1);
  EXPECT_EQ(r["unverifiable"], 2);
  EXPECT_DOUBLE_EQ(r["p_precision"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r["p_recall"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r["n_precision"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r["n_recall"].get<double>(), 1.0);
  // M = [[0, 1/3], [1/2, 1/3]]: trace 1/3, determinant -1/6.
  const double l1 = r["lambda1"].get<double>(), l2 = r["lambda2"].get<double>();
  EXPECT_NEAR(l1, (1 - std::sqrt(7.0)) / 6, 1e-12);
  EXPECT_NEAR(l2, (1 + std::sqrt(7.0)) / 6, 1e-12);
  EXPECT_NEAR(l1 + l2, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(l1 * l2, -1.0 / 6.0, 1e-12);
  EXPECT_EQ(r["lambda_imaginary"], 0.0);

  // Table 5 style, over both rounds: alpha 6, beta 5, n_t+ 3, n_f+ 1, n_t- 5, n_f- 1.
  const nlohmann::json& all = m["overall"];
  EXPECT_EQ(all["rounds"], 2);
  EXPECT_EQ(all["alpha"], 6);
  EXPECT_EQ(all["beta"], 5);
  EXPECT_DOUBLE_EQ(all["p_precision"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(all["p_recall"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(all["n_precision"].get<double>(), 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(all["n_recall"].get<double>(), 5.0 / 6.0);
  EXPECT_EQ(m["unverifiable"], 2);
  EXPECT_EQ(m["unverifiable_reasons"]["forgotten"], 1);
  EXPECT_EQ(m["unverifiable_reasons"]["no_cluster"], 1);
  EXPECT_EQ(m["frames"], 4);
}

TEST(LearningStage, RecallsCanCountOnlyTheSamplesThatCorrectedTheClassifier) {
  const nlohmann::json m = two_rounds("{recall_counts: corrections}");
  EXPECT_EQ(m["recall_counts"], "corrections");
  // Round 1: both true P samples were people it had missed, but of the true N samples only
  // (2,3) had been called human. R- = 1/2: M = [[1/2, 1/3], [1/4, 1/3]], (5 +- sqrt 13) / 12.
  const nlohmann::json& r = round_of(m, 1);
  EXPECT_EQ(r["n_corrections"], 1);
  EXPECT_DOUBLE_EQ(r["p_recall"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r["n_recall"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r["n_precision"].get<double>(), 2.0 / 3.0);
  EXPECT_NEAR(r["lambda1"].get<double>(), (5 + std::sqrt(13.0)) / 12, 1e-12);
  EXPECT_NEAR(r["lambda2"].get<double>(), (5 - std::sqrt(13.0)) / 12, 1e-12);
}

TEST(LearningStage, UndefinedRatesAreNull) {
  LearningRun run("{}");
  // A perfect classifier and no samples: nothing to divide by.
  run.frame(detections(0, 0, {{4, 0, true}, {2, 7, false}}), truth(0, scene()));
  const nlohmann::json r = round_of(run.metrics(), 0);
  EXPECT_EQ(r["alpha"], 0);
  EXPECT_EQ(r["beta"], 0);
  for (const char* k : {"p_precision", "p_recall", "n_precision", "n_recall", "lambda1", "lambda2", "stable"})
    EXPECT_TRUE(r[k].is_null()) << k;
}

TEST(LearningStage, FramesBeforeAnyModelAreRoundMinusOneAndSamplesCountInTheRoundOfTheirFrame) {
  LearningRun run("{}");
  run.frame(detections(0, -1, {{4, 0, false}, {2, 7, false}}), truth(0, scene()));
  run.frame(detections(1, 0, {{4, 0, false}}), truth(1, scene()));
  // Both samples arrive once round 0's model is in use. The one about frame 0 corrects the
  // decision made before any model: it is round -1's, like the miss it corrects.
  run.frame(detections(2, 0, {{4, 0, true}}), truth(2, scene()),
            {{"p", samples(2, +1, {{0, 0}, {1, 0}})}});
  const nlohmann::json m = run.metrics();
  ASSERT_EQ(m["rounds"].size(), 2u);
  const nlohmann::json& before = round_of(m, -1);
  EXPECT_EQ(before["beta"], 1);
  EXPECT_EQ(before["p_samples"], 1);
  EXPECT_EQ(before["p_corrections"], 1);
  const nlohmann::json& first = round_of(m, 0);
  EXPECT_EQ(first["p_samples"], 1);
  EXPECT_EQ(first["p_true"], 1);
  EXPECT_EQ(first["p_corrections"], 1);  // round 0's classifier had missed that person in frame 1
  EXPECT_EQ(first["beta"], 1);
  EXPECT_EQ(m["overall"]["rounds"], 1);
}

TEST(LearningStage, TheSampleLogNamesEverySamplesVerdictAndWhereItWas) {
  pnlidar::testing::ScratchDir out;
  {
    LearningRun run("{sample_log: true, history_frames: 2}", out.path());
    // Frame 0: person A at (4, 0) missed, background at (2, 7) called human.
    run.frame(detections(0, 0, {{4, 0, false}, {2, 7, true}}), truth(0, scene()));
    run.frame(detections(1, 1, {{4, 0, true}}), truth(1, scene()),
              {{"p", samples(1, +1, {{0, 0}})}, {"n", samples(1, -1, {{0, 1}, {0, 0}})}});
    run.frame(detections(2, 1, {}), truth(2, scene()));
    run.frame(detections(3, 1, {}), truth(3, scene()), {{"n", samples(3, -1, {{0, 1}})}});  // frame 0 forgotten
    run.metrics();
  }
  EXPECT_EQ(pnlidar::testing::read_text(out.path() / "learn_samples.csv"),
            "round,port,frame,sequence,cluster,track,label,check,correction,human_iou,x,y\n"
            "0,p_samples,1,0,0,1,1,true,1,1.000,4.000,0.000\n"
            "0,n_samples,1,0,1,1,-1,true,1,0.000,2.000,7.000\n"
            "0,n_samples,1,0,0,1,-1,false,0,1.000,4.000,0.000\n"
            "1,n_samples,3,0,1,1,-1,forgotten,0,0.000,0.000,0.000\n");
}

TEST(LearningStage, SamplesAboutForgottenFramesAreUnverifiableNotGuessed) {
  LearningRun run("{history_frames: 2}");
  for (std::uint64_t seq = 0; seq < 4; ++seq)
    run.frame(detections(seq, 0, {{4, 0, false}}), truth(seq, scene()),
              seq == 3
                  ? std::vector<std::pair<std::string, Packet>>{{"p", samples(3, +1, {{0, 0}, {1, 0}, {2, 0}, {3, 0}})}}
                  : std::vector<std::pair<std::string, Packet>>{});
  const nlohmann::json m = run.metrics();
  const nlohmann::json& r = round_of(m, 0);
  EXPECT_EQ(r["p_samples"], 4);
  EXPECT_EQ(r["p_true"], 2);
  EXPECT_EQ(r["unverifiable"], 2);
  EXPECT_EQ(m["unverifiable_reasons"]["forgotten"], 2);
  EXPECT_DOUBLE_EQ(r["p_precision"].get<double>(), 1.0);  // over the verified samples only
}

TEST(LearningStage, ASampleWhoseRowIsNotItsClustersIsNotTrusted) {
  for (bool check : {true, false}) {
    LearningRun run(check ? "{}" : "{check_rows: false}");
    run.frame(detections(0, 0, {{4, 0, false, {0.25f, 0.75f}}}), truth(0, scene()),
              {{"p", samples(0, +1, {{0, 0, {0.25f, 0.75f}}, {0, 0, {0.75f, 0.25f}}})}});
    const nlohmann::json m = run.metrics();
    EXPECT_EQ(round_of(m, 0)["p_true"], check ? 1 : 2);
    EXPECT_EQ(m["unverifiable_reasons"]["row_mismatch"], check ? 1 : 0);
  }
}

TEST(LearningStage, RecordsEachRoundsTrainingSet) {
  LearningRun run("{}");
  run.frame(detections(0, -1, {}), truth(0, {}), {{"set_in", training_set(0, 5, 5, 0)}});
  run.frame(detections(1, 0, {}), truth(1, {}));
  run.frame(detections(2, 0, {}), truth(2, {}), {{"set_in", training_set(1, 105, 104, 2)}});
  run.frame(detections(3, 1, {}), truth(3, {}));
  const nlohmann::json m = run.metrics();
  EXPECT_EQ(round_of(m, 0)["positives"], 5);
  EXPECT_EQ(round_of(m, 0)["negatives"], 5);
  EXPECT_EQ(round_of(m, 1)["positives"], 105);
  EXPECT_EQ(round_of(m, 1)["negatives"], 104);
  EXPECT_EQ(round_of(m, 1)["training_sequence"], 2);
  EXPECT_TRUE(round_of(m, -1)["positives"].is_null());
}

TEST(LearningStage, ValidationRefusesBadRanges) {
  auto problems = [](const std::string& params) {
    return pnlidar::testing::StageHarness::validate("type: eval.learning\nparams: " + params + "\n").str();
  };
  EXPECT_NE(problems("{test_sequence_range: [5]}").find("give [first, last]"), std::string::npos);
  EXPECT_NE(problems("{test_sequence_range: [9, 3]}").find("the last sequence, 3, is before the first, 9"), std::string::npos);
  EXPECT_NE(problems("{test_sequence_range: [-1, 3]}").find("the first sequence is -1; it must be >= 0"), std::string::npos);
  EXPECT_NE(problems("{ignore_classes: [pedestrian]}").find("also in classes"), std::string::npos);
  EXPECT_NE(problems("{history_frames: 0}").find("history_frames"), std::string::npos);
  EXPECT_EQ(problems("{test_sequence_range: [100, -1]}"), "");
}

}  // namespace
}  // namespace pnlidar::learning_test
