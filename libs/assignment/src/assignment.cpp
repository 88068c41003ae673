#include "pnlidar/assignment/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pnlidar::assignment {
namespace {

void check_size(std::span<const double> cost, std::size_t rows, std::size_t cols, const char* solver) {
  if (cost.size() != rows * cols)
    throw std::invalid_argument(std::string("assignment (") + solver + "): a " + std::to_string(rows) + " x " +
                                std::to_string(cols) + " problem needs " + std::to_string(rows * cols) +
                                " costs, got " + std::to_string(cost.size()));
}

}  // namespace

std::size_t AssignmentSolver::hungarian(std::span<const double> cost, std::size_t rows, std::size_t cols,
                                        std::vector<int>& row_to_col) {
  check_size(cost, rows, cols, "hungarian");
  row_to_col.assign(rows, -1);
  if (rows == 0 || cols == 0) return 0;
  double largest = 0;
  bool any = false;
  for (double c : cost)
    if (std::isfinite(c)) {
      largest = std::max(largest, std::abs(c));
      any = true;
    }
  if (!any) return 0;
  // A forbidden entry costs more than any difference that valid entries can make, so one
  // more valid pair always beats any rearrangement of costs: most pairs first, then least cost.
  const std::size_t n = std::min(rows, cols), m = std::max(rows, cols);
  const double forbidden = (double(n) + 1) * (2 * largest + 1);
  const bool transpose = rows > cols;
  dense_.resize(n * m);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const double v = cost[r * cols + c];
      const std::size_t at = transpose ? c * m + r : r * m + c;
      dense_[at] = std::isfinite(v) ? v : forbidden;
    }
  kuhn_munkres(n, m);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int j = col_of_row_[i];
    if (j < 0) continue;
    const std::size_t r = transpose ? std::size_t(j) : i, c = transpose ? i : std::size_t(j);
    if (!std::isfinite(cost[r * cols + c])) continue;
    row_to_col[r] = int(c);
    ++pairs;
  }
  return pairs;
}

// Rows are added one at a time; each addition grows a shortest augmenting path over the
// reduced costs a(i, j) - u(i) - v(j) (Dijkstra-like, the potentials keep them >= 0).
// Index 0 is a virtual column that anchors the path; rows and columns are 1-based inside.
void AssignmentSolver::kuhn_munkres(std::size_t n, std::size_t m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  u_.assign(n + 1, 0.0);
  v_.assign(m + 1, 0.0);
  p_.assign(m + 1, 0);
  way_.assign(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p_[0] = int(i);
    std::size_t j0 = 0;
    minv_.assign(m + 1, kInf);
    used_.assign(m + 1, 0);
    do {
      used_[j0] = 1;
      const std::size_t i0 = std::size_t(p_[j0]);
      double delta = kInf;
      std::size_t j1 = 0;
      const double* row = dense_.data() + (i0 - 1) * m;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used_[j]) continue;
        const double reduced = row[j - 1] - u_[i0] - v_[j];
        if (reduced < minv_[j]) {
          minv_[j] = reduced;
          way_[j] = int(j0);
        }
        if (minv_[j] < delta) {
          delta = minv_[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used_[j]) {
          u_[std::size_t(p_[j])] += delta;
          v_[j] -= delta;
        } else {
          minv_[j] -= delta;
        }
      }
      j0 = j1;
    } while (p_[j0] != 0);
    do {  // flip the path's edges
      const std::size_t j1 = std::size_t(way_[j0]);
      p_[j0] = p_[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  col_of_row_.assign(n, -1);
  for (std::size_t j = 1; j <= m; ++j)
    if (p_[j] != 0) col_of_row_[std::size_t(p_[j] - 1)] = int(j - 1);
}

std::size_t AssignmentSolver::greedy(std::span<const double> cost, std::size_t rows, std::size_t cols,
                                     std::vector<int>& row_to_col) {
  check_size(cost, rows, cols, "greedy");
  row_to_col.assign(rows, -1);
  entries_.clear();
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      if (const double v = cost[r * cols + c]; std::isfinite(v)) entries_.push_back({v, int(r), int(c)});
  // Smallest first; equal costs in row then column order, so the result does not depend on
  // the sort's implementation.
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.row != b.row ? a.row < b.row : a.col < b.col;
  });
  row_taken_.assign(rows, 0);
  col_taken_.assign(cols, 0);
  std::size_t pairs = 0;
  for (const Entry& e : entries_) {
    if (row_taken_[std::size_t(e.row)] || col_taken_[std::size_t(e.col)]) continue;
    row_taken_[std::size_t(e.row)] = col_taken_[std::size_t(e.col)] = 1;
    row_to_col[std::size_t(e.row)] = e.col;
    if (++pairs == std::min(rows, cols)) break;
  }
  return pairs;
}

}  // namespace pnlidar::assignment
