#include <gtest/gtest.h>

#include <cmath>

#include "pnlidar/scoring/precision_recall.h"

namespace pnlidar::eval {
namespace {

TEST(PrecisionRecall, HandComputedRankingTpFpTpFpTpWithFourTruths) {
  // Ranked: TP (R .25, P 1), FP (.25, .5), TP (.5, 2/3), FP (.5, .5), TP (.75, .6).
  // Precision made monotone from the right: 1 up to R .25, 2/3 up to .5, .6 up to .75.
  // AP = .25 * 1 + .25 * 2/3 + .25 * .6 = 17/30.
  std::vector<RankedDetection> d = {{0.9f, true}, {0.8f, false}, {0.7f, true}, {0.6f, false}, {0.5f, true}};
  PrCurve c = precision_recall(d, 4);
  ASSERT_EQ(c.points.size(), 5u);
  EXPECT_DOUBLE_EQ(c.points[1].recall, 0.25);
  EXPECT_DOUBLE_EQ(c.points[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(c.points[4].recall, 0.75);
  EXPECT_DOUBLE_EQ(c.points[4].precision, 0.6);
  EXPECT_FLOAT_EQ(c.points[2].threshold, 0.7f);
  EXPECT_NEAR(c.ap, 17.0 / 30.0, 1e-12);
}

TEST(PrecisionRecall, RanksByScoreWhateverTheOrderGiven) {
  std::vector<RankedDetection> d = {{0.5f, true}, {0.6f, false}, {0.9f, true}, {0.7f, true}, {0.8f, false}};
  EXPECT_NEAR(precision_recall(d, 4).ap, 17.0 / 30.0, 1e-12);
}

TEST(PrecisionRecall, APerfectRankingHasApOne) {
  std::vector<RankedDetection> d = {{0.9f, true}, {0.95f, true}, {0.2f, false}, {0.1f, false}};
  PrCurve c = precision_recall(d, 2);
  EXPECT_DOUBLE_EQ(c.ap, 1.0);
  EXPECT_DOUBLE_EQ(c.points.back().recall, 1.0);
  EXPECT_DOUBLE_EQ(c.points.back().precision, 0.5);
}

TEST(PrecisionRecall, InterpolationTakesTheBestPrecisionAtOrBeyondEachRecall) {
  // FP, TP, TP with 2 truths: raw P .5 at R .5, P 2/3 at R 1. Interpolated: 2/3 everywhere,
  // so AP = 2/3 (the raw area would be .5 * .5 + .5 * 2/3 = 7/12).
  std::vector<RankedDetection> d = {{0.9f, false}, {0.8f, true}, {0.7f, true}};
  EXPECT_NEAR(precision_recall(d, 2).ap, 2.0 / 3.0, 1e-12);
}

TEST(PrecisionRecall, TiedScoresEnterTheCurveTogether) {
  for (bool tp_first : {true, false}) {
    std::vector<RankedDetection> d = {{0.9f, tp_first}, {0.9f, !tp_first}};
    PrCurve c = precision_recall(d, 1);
    ASSERT_EQ(c.points.size(), 1u);
    EXPECT_DOUBLE_EQ(c.points[0].precision, 0.5);
    EXPECT_DOUBLE_EQ(c.ap, 0.5);
  }
}

TEST(PrecisionRecall, TruthsNoDetectionFoundCapTheRecall) {
  std::vector<RankedDetection> d = {{0.9f, true}, {0.8f, true}};
  EXPECT_DOUBLE_EQ(precision_recall(d, 4).ap, 0.5);
  EXPECT_DOUBLE_EQ(precision_recall({}, 4).ap, 0.0);
}

TEST(PrecisionRecall, WithoutTruthsApIsUndefined) {
  std::vector<RankedDetection> d = {{0.9f, false}};
  PrCurve c = precision_recall(d, 0);
  EXPECT_TRUE(std::isnan(c.ap));
  EXPECT_TRUE(c.points.empty());
}

}  // namespace
}  // namespace pnlidar::eval
