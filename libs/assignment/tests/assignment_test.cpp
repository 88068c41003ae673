#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "pnlidar/assignment/assignment.h"

namespace pnlidar::assignment {
namespace {

constexpr double kForbidden = std::numeric_limits<double>::infinity();

double total(const std::vector<double>& cost, std::size_t cols, const std::vector<int>& a) {
  double sum = 0;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (a[r] >= 0) sum += cost[r * cols + std::size_t(a[r])];
  return sum;
}

// Every row's column is allowed, and no column is used twice.
void expect_valid(const std::vector<double>& cost, std::size_t rows, std::size_t cols, const std::vector<int>& a) {
  ASSERT_EQ(a.size(), rows);
  std::vector<int> used(cols, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    if (a[r] < 0) continue;
    ASSERT_LT(std::size_t(a[r]), cols);
    EXPECT_TRUE(std::isfinite(cost[r * cols + std::size_t(a[r])])) << "row " << r << " took a forbidden entry";
    EXPECT_EQ(used[std::size_t(a[r])]++, 0) << "column " << a[r] << " used twice";
  }
}

// Exhaustive search: the most pairs, then the least cost.
struct Best {
  std::size_t pairs = 0;
  double cost = 0;
};
void brute_force(const std::vector<double>& cost, std::size_t rows, std::size_t cols, std::size_t r,
                 std::vector<char>& used, std::size_t pairs, double sum, Best& best) {
  if (r == rows) {
    if (pairs > best.pairs || (pairs == best.pairs && sum < best.cost)) best = {pairs, sum};
    return;
  }
  brute_force(cost, rows, cols, r + 1, used, pairs, sum, best);  // row r left out
  for (std::size_t c = 0; c < cols; ++c) {
    const double v = cost[r * cols + c];
    if (used[c] || !std::isfinite(v)) continue;
    used[c] = 1;
    brute_force(cost, rows, cols, r + 1, used, pairs + 1, sum + v, best);
    used[c] = 0;
  }
}

// A random cost matrix of 1 to max_size rows and columns, entries in [lo, hi), each forbidden
// with probability p_forbidden.
struct RandomCosts {
  std::size_t rows = 0, cols = 0;
  std::vector<double> cost;
};
RandomCosts random_costs(std::mt19937_64& rng, std::size_t max_size, double lo, double hi, double p_forbidden) {
  std::uniform_int_distribution<std::size_t> size(1, max_size);
  std::uniform_real_distribution<double> value(lo, hi);
  std::bernoulli_distribution forbidden(p_forbidden);
  RandomCosts m;
  m.rows = size(rng);
  m.cols = size(rng);
  m.cost.resize(m.rows * m.cols);
  for (double& c : m.cost) c = forbidden(rng) ? kForbidden : value(rng);
  return m;
}

TEST(Hungarian, SquareTextbookCase) {
  // Optimum 1 + 2 + 2 = 5: row 0 -> 1, row 1 -> 0, row 2 -> 2.
  const std::vector<double> cost = {4, 1, 3,  //
                                    2, 0, 5,  //
                                    3, 2, 2};
  AssignmentSolver s;
  std::vector<int> a;
  EXPECT_EQ(s.hungarian(cost, 3, 3, a), 3u);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(total(cost, 3, a), 5.0);
}

TEST(Hungarian, RectangularBothWays) {
  AssignmentSolver s;
  std::vector<int> a;
  // Two tracks, three observations: the middle column is nobody's best but both rows
  // cannot have column 0.
  const std::vector<double> wide = {1, 2, 9,  //
                                    1, 3, 9};
  EXPECT_EQ(s.hungarian(wide, 2, 3, a), 2u);
  EXPECT_DOUBLE_EQ(total(wide, 3, a), 3.0);  // 2 + 1 beats 1 + 3
  EXPECT_EQ(a, (std::vector<int>{1, 0}));
  // Three tracks, two observations (transposed inside): one row stays unassigned.
  const std::vector<double> tall = {1, 1,  //
                                    2, 3,  //
                                    9, 9};
  EXPECT_EQ(s.hungarian(tall, 3, 2, a), 2u);
  EXPECT_EQ(a, (std::vector<int>{1, 0, -1}));
  EXPECT_DOUBLE_EQ(total(tall, 2, a), 3.0);
}

TEST(Hungarian, ForbiddenEntriesAreNeverTakenAndMostPairsComeFirst) {
  AssignmentSolver s;
  std::vector<int> a;
  // Row 1 can only take column 0. The cheapest single pair (0, 0) would leave it alone; the
  // optimum pairs both rows although its cost is higher.
  const std::vector<double> cost = {0.1, 5,  //
                                    0.2, kForbidden};
  EXPECT_EQ(s.hungarian(cost, 2, 2, a), 2u);
  EXPECT_EQ(a, (std::vector<int>{1, 0}));
  EXPECT_EQ(s.greedy(cost, 2, 2, a), 1u);  // greedy takes 0.1 first and strands row 1
  EXPECT_EQ(a, (std::vector<int>{0, -1}));

  const std::vector<double> none(6, kForbidden);
  EXPECT_EQ(s.hungarian(none, 2, 3, a), 0u);
  EXPECT_EQ(a, (std::vector<int>{-1, -1}));
  EXPECT_EQ(s.hungarian({}, 0, 4, a), 0u);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(s.hungarian({}, 3, 0, a), 0u);
  EXPECT_EQ(a, (std::vector<int>{-1, -1, -1}));
}

TEST(Hungarian, TallMatrixWithRowsThatCanTakeNothing) {
  // Five rows, two columns (solved transposed inside); rows 0, 2 and 4 have no allowed
  // entry. The cheapest single pair (3, 0) = 1 would leave row 1 alone; two pairs win.
  const std::vector<double> cost = {kForbidden, kForbidden,  //
                                    3,          kForbidden,  //
                                    kForbidden, kForbidden,  //
                                    1,          2,           //
                                    kForbidden, kForbidden};
  AssignmentSolver s;
  std::vector<int> a;
  EXPECT_EQ(s.hungarian(cost, 5, 2, a), 2u);
  EXPECT_EQ(a, (std::vector<int>{-1, 0, -1, 1, -1}));
  EXPECT_DOUBLE_EQ(total(cost, 2, a), 5.0);
  EXPECT_EQ(s.greedy(cost, 5, 2, a), 1u);
  EXPECT_EQ(a, (std::vector<int>{-1, -1, -1, 0, -1}));
}

TEST(Hungarian, FiniteCostsPairEveryRowOrColumnAtTheLeastCost) {
  // Every size from 1 x 1 to 6 x 6 with no forbidden entry: min(rows, cols) pairs, as
  // CLEAR MOT's matching of objects to hypotheses within the threshold needs.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> value(0.0, 5.0);
  AssignmentSolver s;  // reused across sizes, as in per-frame use
  std::vector<int> a;
  for (std::size_t rows = 1; rows <= 6; ++rows)
    for (std::size_t cols = 1; cols <= 6; ++cols)
      for (int trial = 0; trial < 5; ++trial) {
        std::vector<double> cost(rows * cols);
        for (double& c : cost) c = value(rng);
        Best best;
        std::vector<char> used(cols, 0);
        brute_force(cost, rows, cols, 0, used, 0, 0.0, best);
        ASSERT_EQ(s.hungarian(cost, rows, cols, a), std::min(rows, cols)) << rows << " x " << cols;
        expect_valid(cost, rows, cols, a);
        ASSERT_NEAR(total(cost, cols, a), best.cost, 1e-9) << rows << " x " << cols;
      }
}

TEST(AssignmentSolver, RefusesACostMatrixOfTheWrongSize) {
  AssignmentSolver s;
  std::vector<int> a;
  const std::vector<double> three = {1, 2, 3};
  EXPECT_THROW(s.hungarian(three, 2, 2, a), std::invalid_argument);
  EXPECT_THROW(s.greedy(three, 2, 2, a), std::invalid_argument);
}

TEST(Greedy, TakesTheGlobalMinimumFirstAndCanBeWorse) {
  // Greedy takes (0, 1) = 0.5, which leaves row 1 with column 0 at 8: 8.5 in all. The
  // optimum is 1 + 1 = 2.
  const std::vector<double> cost = {1, 0.5,  //
                                    8, 1};
  AssignmentSolver s;
  std::vector<int> greedy, optimal;
  s.greedy(cost, 2, 2, greedy);
  s.hungarian(cost, 2, 2, optimal);
  EXPECT_EQ(greedy, (std::vector<int>{1, 0}));
  EXPECT_EQ(optimal, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(total(cost, 2, greedy), 8.5);
  EXPECT_DOUBLE_EQ(total(cost, 2, optimal), 2.0);
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 rng(20200512);
  AssignmentSolver s;
  std::vector<int> a;
  for (int trial = 0; trial < 600; ++trial) {
    // Negative entries too: the tracker's costs d^2 + ln|S| can be.
    const auto [rows, cols, cost] = random_costs(rng, 6, -2.0, 6.0, 0.3);
    Best best;
    std::vector<char> used(cols, 0);
    brute_force(cost, rows, cols, 0, used, 0, 0.0, best);
    const std::size_t pairs = s.hungarian(cost, rows, cols, a);
    expect_valid(cost, rows, cols, a);
    ASSERT_EQ(pairs, best.pairs) << "trial " << trial << " (" << rows << " x " << cols << ")";
    ASSERT_NEAR(total(cost, cols, a), best.cost, 1e-9) << "trial " << trial << " (" << rows << " x " << cols << ")";
  }
}

TEST(Greedy, IsRepeatedGlobalMinimum) {
  std::mt19937_64 rng(7);
  AssignmentSolver s;
  std::vector<int> a;
  for (int trial = 0; trial < 300; ++trial) {
    const auto [rows, cols, cost] = random_costs(rng, 7, 0.0, 10.0, 0.25);
    s.greedy(cost, rows, cols, a);
    expect_valid(cost, rows, cols, a);
    // The rule spelled out: find the smallest entry left, take it, strike its row and column.
    std::vector<double> left = cost;
    std::vector<int> expected(rows, -1);
    for (;;) {
      std::size_t at = left.size();
      for (std::size_t i = 0; i < left.size(); ++i)
        if (std::isfinite(left[i]) && (at == left.size() || left[i] < left[at])) at = i;
      if (at == left.size()) break;
      const std::size_t r = at / cols, c = at % cols;
      expected[r] = int(c);
      for (std::size_t k = 0; k < cols; ++k) left[r * cols + k] = kForbidden;
      for (std::size_t k = 0; k < rows; ++k) left[k * cols + c] = kForbidden;
    }
    ASSERT_EQ(a, expected) << "trial " << trial;
  }
}

}  // namespace
}  // namespace pnlidar::assignment
