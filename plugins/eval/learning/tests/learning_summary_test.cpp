// The flat summary of a learning run that sweeps and reports collect.

#include <gtest/gtest.h>

#include "learning_report.h"

namespace pnlidar::eval {
namespace {

TEST(LearningSummary, ComparesTheFirstScoredRoundWithTheLastOneUsed) {
  auto scored = [](double ap) {
    RoundRecord r;
    r.test = ModelScore{};
    r.test->score.curve.ap = ap;
    return r;
  };
  std::map<std::int64_t, RoundRecord> rounds;
  rounds[-1] = RoundRecord{};  // frames before any model: never a summary round
  rounds[0] = scored(0.8);
  rounds[1] = scored(0.9);
  rounds[2] = scored(0.6);
  rounds[2].gate = GateFacts{false, "worse on validation", 0.99, 0.95};  // refused: not the model in use
  rounds[3] = RoundRecord{};  // trained, not scored yet
  const nlohmann::json s = summary_json(rounds);
  EXPECT_EQ(s["initial_round"], 0);
  EXPECT_EQ(s["final_round"], 1);
  EXPECT_DOUBLE_EQ(s["final_ap"].get<double>(), 0.9);
  EXPECT_NEAR(s["gain"].get<double>(), 0.1, 1e-12);
  EXPECT_TRUE(summary_json({})["final_ap"].is_null());
}

}  // namespace
}  // namespace pnlidar::eval
