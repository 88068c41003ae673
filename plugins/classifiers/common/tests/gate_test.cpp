// The acceptance gate's score and rule (framework-free core).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "pnlidar/classify/gate.h"

namespace pnlidar::classify {
namespace {

TEST(AveragePrecision, IsOneWhenEveryPositiveRanksFirstAndFallsWithEachNegativeAboveOne) {
  const std::vector<std::int8_t> labels = {1, -1, 1, -1};
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{0.9f, 0.2f, 0.8f, 0.1f}, labels), 1.0);
  // Ranked: +, -, +, -: precisions 1 and 2/3.
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{0.9f, 0.8f, 0.7f, 0.1f}, labels), (1.0 + 2.0 / 3.0) / 2);
  // The wrong way round: -, -, +, + would be 1/3 and 2/4.
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{0.1f, 0.9f, 0.2f, 0.8f}, labels), (1.0 / 3 + 2.0 / 4) / 2);
}

TEST(AveragePrecision, TiesAreRankedTogetherSoTheRowOrderNeverMatters) {
  // All four tied: each positive gets the precision of the whole group, 1/2.
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}, std::vector<std::int8_t>{1, -1, 1, -1}),
                   0.5);
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}, std::vector<std::int8_t>{-1, -1, 1, 1}),
                   0.5);
}

TEST(AveragePrecision, ANaNScoreRanksLastAndNoPositiveIsNaN) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_DOUBLE_EQ(average_precision(std::vector<float>{nan, 0.1f}, std::vector<std::int8_t>{1, -1}), 0.5);
  EXPECT_TRUE(std::isnan(average_precision(std::vector<float>{0.3f}, std::vector<std::int8_t>{-1})));
  EXPECT_THROW(average_precision(std::vector<float>{0.3f}, std::vector<std::int8_t>{}), std::invalid_argument);
}

TEST(MeanLogLikelihood, TellsApartTwoModelsThatBothRankEveryValidationSamplePerfectly) {
  const std::vector<std::int8_t> labels = {1, 1, -1, -1};
  const std::vector<float> sure = {0.99f, 0.95f, 0.02f, 0.05f};
  const std::vector<float> hesitant = {0.55f, 0.52f, 0.48f, 0.45f};
  ASSERT_DOUBLE_EQ(average_precision(sure, labels), 1.0);
  ASSERT_DOUBLE_EQ(average_precision(hesitant, labels), 1.0);
  const double expected = (std::log(0.99) + std::log(0.95) + std::log(0.98) + std::log(0.95)) / 4;
  EXPECT_NEAR(mean_log_likelihood(sure, labels), expected, 1e-6);
  EXPECT_GT(mean_log_likelihood(sure, labels), mean_log_likelihood(hesitant, labels));
  EXPECT_LT(mean_log_likelihood(hesitant, labels), std::log(0.5) + 0.2);
}

TEST(MeanLogLikelihood, ClampsSoOneCertainMistakeCostsAtMostFourteenNats) {
  // P(human) = 0 for a human: log(1e-6) instead of -inf.
  EXPECT_NEAR(mean_log_likelihood(std::vector<float>{0.0f}, std::vector<std::int8_t>{1}), std::log(1e-6), 1e-9);
  EXPECT_NEAR(mean_log_likelihood(std::vector<float>{1.0f}, std::vector<std::int8_t>{-1}), std::log(1e-6), 1e-9);
  EXPECT_NEAR(mean_log_likelihood(std::vector<float>{1.0f}, std::vector<std::int8_t>{1}), std::log(1 - 1e-6), 1e-9);
}

TEST(MeanLogLikelihood, ANaNProbabilityCountsAsTheWorstAndNoRowsIsNaN) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A model that predicts NaN must never look better than one that is merely wrong.
  EXPECT_NEAR(mean_log_likelihood(std::vector<float>{nan, nan}, std::vector<std::int8_t>{1, -1}), std::log(1e-6), 1e-9);
  EXPECT_TRUE(std::isnan(mean_log_likelihood(std::vector<float>{}, std::vector<std::int8_t>{})));
  EXPECT_THROW(mean_log_likelihood(std::vector<float>{0.3f}, std::vector<std::int8_t>{}), std::invalid_argument);
}

TEST(GateRule, ANewModelIsRefusedOnlyWhenItScoresWorseByMoreThanTheTolerance) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(decide(0.90, 0.90, 0).accepted);
  EXPECT_TRUE(decide(0.90, 0.95, 0).accepted);
  EXPECT_FALSE(decide(0.90, 0.89, 0).accepted);
  EXPECT_EQ(decide(0.90, 0.89, 0).reason, "scores worse");
  EXPECT_TRUE(decide(0.90, 0.89, 0.02).accepted);
  EXPECT_EQ(decide(nan, 0.5, 0).reason, "no model in use");
  EXPECT_TRUE(decide(0.9, nan, 0).accepted);  // nothing to judge by: the paper's behaviour
  EXPECT_EQ(decide(0.9, nan, 0).reason, "no validation samples of both classes");
}

}  // namespace
}  // namespace pnlidar::classify
