#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/min_cost_assignment.h"

namespace pnlidar::eval {
namespace {

// The least total cost over every way of giving min(rows, cols) rows distinct columns.
double brute_force(std::size_t rows, std::size_t cols, const std::vector<double>& cost) {
  const bool wide = rows <= cols;
  const std::size_t n = wide ? rows : cols, m = wide ? cols : rows;
  std::vector<std::size_t> pick(m);
  std::iota(pick.begin(), pick.end(), 0);
  double best = 1e300;
  do {  // the first n of each permutation of the longer side (repeats are harmless)
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += wide ? cost[i * cols + pick[i]] : cost[pick[i] * cols + i];
    best = std::min(best, total);
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

double total_of(std::span<const int> col_of_row, std::size_t cols, const std::vector<double>& cost) {
  double total = 0;
  for (std::size_t r = 0; r < col_of_row.size(); ++r)
    if (col_of_row[r] >= 0) total += cost[r * cols + std::size_t(col_of_row[r])];
  return total;
}

TEST(MinCostAssignment, BeatsTheGreedyChoiceOnASmallExample) {
  // Greedy takes the 1 and is then forced into the 10: total 11. The optimum is 2 + 3 = 5.
  MinCostAssignment a;
  std::vector<double> cost = {1, 2,
                              3, 10};
  auto col = a.solve(2, 2, cost);
  EXPECT_EQ(col[0], 1);
  EXPECT_EQ(col[1], 0);
}

TEST(MinCostAssignment, MatchesBruteForceOnRandomRectangularProblems) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  MinCostAssignment a;  // reused across sizes, as in per-frame use
  for (std::size_t rows = 1; rows <= 6; ++rows)
    for (std::size_t cols = 1; cols <= 6; ++cols)
      for (int trial = 0; trial < 5; ++trial) {
        std::vector<double> cost(rows * cols);
        for (double& c : cost) c = u(rng);
        auto col = a.solve(rows, cols, cost);
        ASSERT_EQ(col.size(), rows);
        std::vector<int> used;
        for (int c : col)
          if (c >= 0) used.push_back(c);
        ASSERT_EQ(used.size(), std::min(rows, cols)) << rows << "x" << cols;
        std::sort(used.begin(), used.end());
        EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "a column given twice";
        EXPECT_NEAR(total_of(col, cols, cost), brute_force(rows, cols, cost), 1e-9) << rows << "x" << cols;
      }
}

TEST(MinCostAssignment, HandlesEmptyProblemsAndRefusesBadCosts) {
  MinCostAssignment a;
  EXPECT_TRUE(a.solve(0, 3, {}).empty());
  auto none = a.solve(2, 0, {});
  EXPECT_EQ(std::vector<int>(none.begin(), none.end()), (std::vector<int>{-1, -1}));
  std::vector<double> short_cost = {1, 2, 3};
  EXPECT_THROW(a.solve(2, 2, short_cost), std::invalid_argument);
  std::vector<double> infinite = {1, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(a.solve(1, 2, infinite), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::eval
