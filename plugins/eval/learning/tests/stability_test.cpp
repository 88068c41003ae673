#include "stability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pnlidar::eval {
namespace {

TEST(ExpertRates, AreEquationFifteen) {
  // n_t+ 6, n_f+ 2, n_t- 3, n_f- 1, alpha 12, beta 8; recalls of every true sample.
  const ExpertRates r = expert_rates({6, 2, 3, 1, 12, 8, 6, 3});
  EXPECT_DOUBLE_EQ(r.p_precision, 0.75);
  EXPECT_DOUBLE_EQ(r.p_recall, 0.75);
  EXPECT_DOUBLE_EQ(r.n_precision, 0.75);
  EXPECT_DOUBLE_EQ(r.n_recall, 0.25);
}

TEST(ExpertRates, RecallsMayCountOnlyTheCorrections) {
  // Of the 6 and 3 true samples, 2 and 1 corrected the classifier: the precisions stay.
  const ExpertRates r = expert_rates({6, 2, 3, 1, 12, 8, 2, 1});
  EXPECT_DOUBLE_EQ(r.p_precision, 0.75);
  EXPECT_DOUBLE_EQ(r.p_recall, 0.25);
  EXPECT_DOUBLE_EQ(r.n_precision, 0.75);
  EXPECT_DOUBLE_EQ(r.n_recall, 1.0 / 12.0);
}

TEST(ExpertRates, AreUndefinedWithoutSamplesOrErrorsAndSoIsTheMatrix) {
  const ExpertRates none = expert_rates({});
  EXPECT_TRUE(std::isnan(none.p_precision));
  EXPECT_TRUE(std::isnan(none.p_recall));
  EXPECT_TRUE(std::isnan(none.n_precision));
  EXPECT_TRUE(std::isnan(none.n_recall));
  EXPECT_FALSE(stability_matrix(none));
  // A classifier without false positives leaves R- undefined.
  EXPECT_FALSE(stability_matrix(expert_rates({4, 0, 2, 0, 0, 5, 4, 2})));
  // A P-expert that was always wrong: (1 - P+) / P+ divides by zero.
  EXPECT_FALSE(stability_matrix(expert_rates({0, 3, 2, 0, 4, 5, 0, 2})));
}

TEST(ExpertRates, RecallAsPrintedMayExceedOne) {
  // More true positive samples than the classifier's false negatives: R+ = n_t+ / beta.
  EXPECT_DOUBLE_EQ(expert_rates({5, 0, 1, 0, 1, 2, 5, 1}).p_recall, 2.5);
}

TEST(StabilityMatrix, IsDiagonalWhenBothExpertsArePrecise) {
  // Table 5, first row: P+ = P- = 1, R+ = 0.714, R- = 0.0215 give 0.9785 and 0.286.
  const auto m = stability_matrix({1.0, 0.714, 1.0, 0.0215});
  ASSERT_TRUE(m);
  EXPECT_DOUBLE_EQ((*m)[0], 1 - 0.0215);
  EXPECT_DOUBLE_EQ((*m)[1], 0.0);
  EXPECT_DOUBLE_EQ((*m)[2], 0.0);
  EXPECT_DOUBLE_EQ((*m)[3], 1 - 0.714);
  const Eigenvalues e = eigenvalues_2x2(*m);
  EXPECT_DOUBLE_EQ(e.lambda1, 0.9785);
  EXPECT_DOUBLE_EQ(e.lambda2, 0.286);
  EXPECT_FALSE(e.is_complex());
  EXPECT_TRUE(e.stable());
}

TEST(StabilityMatrix, OffDiagonalTermsAsPrinted) {
  // P+ = R+ = P- = 0.75, R- = 0.25.
  const auto m = stability_matrix({0.75, 0.75, 0.75, 0.25});
  ASSERT_TRUE(m);
  EXPECT_DOUBLE_EQ((*m)[0], 0.75);
  EXPECT_DOUBLE_EQ((*m)[1], 0.25);        // (1 - 0.75) / 0.75 * 0.75
  EXPECT_DOUBLE_EQ((*m)[2], 1.0 / 12.0);  // (1 - 0.75) / 0.75 * 0.25
  EXPECT_DOUBLE_EQ((*m)[3], 0.25);
}

TEST(Eigenvalues, MatchTheClosedFormOfANonDiagonalMatrix) {
  // [[0.75, 0.25], [1/12, 0.25]]: trace 1, determinant 1/6, so (1 +- sqrt(1 - 4/6)) / 2.
  const std::array<double, 4> m{0.75, 0.25, 1.0 / 12.0, 0.25};
  const Eigenvalues e = eigenvalues_2x2(m);
  EXPECT_NEAR(e.lambda1, 0.5 + std::sqrt(1.0 / 12.0), 1e-15);
  EXPECT_NEAR(e.lambda2, 0.5 - std::sqrt(1.0 / 12.0), 1e-15);
  // Both are roots of det(M - lambda I).
  for (double l : {e.lambda1, e.lambda2}) EXPECT_NEAR((m[0] - l) * (m[3] - l) - m[1] * m[2], 0.0, 1e-15);
  EXPECT_NEAR(e.spectral_radius(), 0.5 + std::sqrt(1.0 / 12.0), 1e-15);
}

TEST(Eigenvalues, Lambda1FollowsTheFirstDiagonalEntry) {
  const Eigenvalues low_first = eigenvalues_2x2({0.2, 0.0, 0.0, 0.9});
  EXPECT_DOUBLE_EQ(low_first.lambda1, 0.2);
  EXPECT_DOUBLE_EQ(low_first.lambda2, 0.9);
  // [[0, 1/3], [1/2, 1/3]]: (1 -+ sqrt 7) / 6; lambda1 is the one nearer 0.
  const Eigenvalues mixed = eigenvalues_2x2({0.0, 1.0 / 3.0, 0.5, 1.0 / 3.0});
  EXPECT_NEAR(mixed.lambda1, (1 - std::sqrt(7.0)) / 6, 1e-15);
  EXPECT_NEAR(mixed.lambda2, (1 + std::sqrt(7.0)) / 6, 1e-15);
  const Eigenvalues equal = eigenvalues_2x2({0.5, 0.09, 0.01, 0.5});
  EXPECT_NEAR(equal.lambda1, 0.53, 1e-15);
  EXPECT_NEAR(equal.lambda2, 0.47, 1e-15);
}

TEST(Eigenvalues, ComplexPairsReportTheirRealPartAndModulus) {
  // A rotation scaled by 1/sqrt 2: 0.5 +- 0.5i. (Eq. 14 never gives this: its entries are >= 0.)
  const Eigenvalues e = eigenvalues_2x2({0.5, -0.5, 0.5, 0.5});
  EXPECT_TRUE(e.is_complex());
  EXPECT_DOUBLE_EQ(e.lambda1, 0.5);
  EXPECT_DOUBLE_EQ(e.lambda2, 0.5);
  EXPECT_DOUBLE_EQ(e.imaginary, 0.5);
  EXPECT_DOUBLE_EQ(e.spectral_radius(), std::sqrt(0.5));
  EXPECT_TRUE(e.stable());
}

TEST(Eigenvalues, ARecallAboveOneCanMakeTheSystemUnstable) {
  // R+ = 2.5 with precise experts: lambda2 = 1 - 2.5, an oscillation that grows.
  const Eigenvalues e = eigenvalues_2x2(*stability_matrix({1.0, 2.5, 1.0, 0.5}));
  EXPECT_DOUBLE_EQ(e.lambda2, -1.5);
  EXPECT_DOUBLE_EQ(e.spectral_radius(), 1.5);
  EXPECT_FALSE(e.stable());
}

}  // namespace
}  // namespace pnlidar::eval
