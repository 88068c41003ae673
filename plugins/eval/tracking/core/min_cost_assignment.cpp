#include "min_cost_assignment.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pnlidar::eval {

std::span<const int> MinCostAssignment::solve(std::size_t rows, std::size_t cols, std::span<const double> cost) {
  if (cost.size() != rows * cols)
    throw std::invalid_argument("assignment: a " + std::to_string(rows) + " x " + std::to_string(cols) +
                                " problem needs " + std::to_string(rows * cols) + " costs, got " +
                                std::to_string(cost.size()));
  for (double c : cost)
    if (!std::isfinite(c)) throw std::invalid_argument("assignment: every cost must be finite");
  col_of_row_.assign(rows, -1);
  if (rows == 0 || cols == 0) return col_of_row_;
  // The method below wants no more rows than columns; a tall problem is solved transposed.
  if (rows <= cols) solve_wide(rows, cols, false, cost);
  else solve_wide(cols, rows, true, cost);
  return col_of_row_;
}

// n <= m. Indices are 1-based inside, with column 0 a virtual start for each augmentation.
void MinCostAssignment::solve_wide(std::size_t n, std::size_t m, bool transposed, std::span<const double> cost) {
  const std::size_t stride = transposed ? n : m;
  auto at = [&](std::size_t i, std::size_t j) {  // 1-based row i of n, column j of m
    return transposed ? cost[(j - 1) * stride + (i - 1)] : cost[(i - 1) * stride + (j - 1)];
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  row_potential_.assign(n + 1, 0.0);
  col_potential_.assign(m + 1, 0.0);
  row_of_col_.assign(m + 1, 0);
  previous_col_.assign(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    row_of_col_[0] = i;
    std::size_t col = 0;
    slack_.assign(m + 1, kInf);
    visited_.assign(m + 1, 0);
    do {
      visited_[col] = 1;
      const std::size_t row = row_of_col_[col];
      double delta = kInf;
      std::size_t next = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (visited_[j]) continue;
        const double reduced = at(row, j) - row_potential_[row] - col_potential_[j];
        if (reduced < slack_[j]) slack_[j] = reduced, previous_col_[j] = col;
        if (slack_[j] < delta) delta = slack_[j], next = j;
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (visited_[j]) {
          row_potential_[row_of_col_[j]] += delta;
          col_potential_[j] -= delta;
        } else {
          slack_[j] -= delta;
        }
      }
      col = next;
    } while (row_of_col_[col] != 0);
    do {  // flip the augmenting path back to the start
      const std::size_t before = previous_col_[col];
      row_of_col_[col] = row_of_col_[before];
      col = before;
    } while (col != 0);
  }
  for (std::size_t j = 1; j <= m; ++j) {
    if (row_of_col_[j] == 0) continue;
    const std::size_t r = row_of_col_[j] - 1, c = j - 1;
    if (transposed) col_of_row_[c] = int(r);
    else col_of_row_[r] = int(c);
  }
}

}  // namespace pnlidar::eval
