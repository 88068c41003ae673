#pragma once

// Global nearest neighbour association: which observation updates which track.
//
// The cost matrix has one row per track and one column per observation; an entry that is
// not finite (+inf) is outside the gate and may not be chosen. Both solvers return at most
// one column per row and one row per column.
//  - hungarian: the optimal assignment. It first pairs as many rows as the gates allow, then,
//    among those assignments, takes the one of least total cost (the usual GNN rule). Kuhn-
//    Munkres with row potentials and shortest augmenting paths, O(n^2 m) for n <= m; a wider
//    than tall matrix is transposed.
//  - greedy: what the authors' "NN" does: repeatedly take the smallest remaining entry and
//    strike out its row and column. Cheaper, not optimal (the tests show a case).

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "tracking_types.h"

namespace pnlidar::tracking {

// The chi-square quantile for 2 degrees of freedom: the squared Mahalanobis distance within
// which a true observation falls with probability p (0.99 -> 9.21).
inline double chi_square_2dof_quantile(double p) { return -2.0 * std::log1p(-p); }

class AssignmentSolver {
 public:
  // `cost` is rows x cols, row-major. Fills row_to_col (size rows; -1: unassigned) and
  // returns the number of pairs. Reuses its buffers from call to call.
  std::size_t solve(AssociationKind kind, std::span<const double> cost, std::size_t rows, std::size_t cols,
                    std::vector<int>& row_to_col);
  std::size_t hungarian(std::span<const double> cost, std::size_t rows, std::size_t cols,
                        std::vector<int>& row_to_col);
  std::size_t greedy(std::span<const double> cost, std::size_t rows, std::size_t cols, std::vector<int>& row_to_col);

 private:
  struct Entry {
    double cost;
    int row, col;
  };
  // Hungarian on an n x m matrix (n <= m) held in dense_, into col_of_row_.
  void kuhn_munkres(std::size_t n, std::size_t m);

  std::vector<double> dense_;  // gated entries replaced by a large finite cost
  std::vector<double> u_, v_, minv_;
  std::vector<int> p_, way_, col_of_row_;
  std::vector<char> used_;
  std::vector<Entry> entries_;
  std::vector<char> row_taken_, col_taken_;
};

}  // namespace pnlidar::tracking
