#pragma once

// Optimal and greedy one-to-one assignment of rows to columns, shared by the tracker's
// association (trackers.ukf) and the CLEAR MOT matching (eval.tracking). Plain C++20.
//
// The cost matrix is rows x cols, row-major. An entry that is not finite (+inf) is forbidden:
// no solver ever pairs it. Both solvers give each row at most one column and each column at
// most one row.
//  - hungarian: the optimal assignment. It first pairs as many rows as the allowed entries
//    permit, then, among those assignments, takes the one of least total cost (the usual
//    GNN rule, and CLEAR MOT's with +inf beyond the distance threshold). Kuhn-Munkres with
//    potentials and shortest augmenting paths, O(n^2 m) for n <= m; a taller than wide
//    matrix is transposed. Costs may be negative.
//  - greedy: repeatedly take the smallest allowed entry left and strike out its row and
//    column (the "NN" rule). Cheaper, not optimal (the tests show a case).

#include <cstddef>
#include <span>
#include <vector>

namespace pnlidar::assignment {

class AssignmentSolver {
 public:
  // Fill row_to_col (size rows; -1: unassigned) and return the number of pairs. Throws
  // std::invalid_argument when cost does not hold rows * cols entries. Buffers are kept
  // from call to call: once grown, solving allocates nothing.
  std::size_t hungarian(std::span<const double> cost, std::size_t rows, std::size_t cols,
                        std::vector<int>& row_to_col);
  std::size_t greedy(std::span<const double> cost, std::size_t rows, std::size_t cols, std::vector<int>& row_to_col);

 private:
  struct Entry {
    double cost;
    int row, col;
  };
  // Hungarian on the n x m matrix (n <= m) held in dense_, into col_of_row_.
  void kuhn_munkres(std::size_t n, std::size_t m);

  std::vector<double> dense_;  // forbidden entries replaced by a large finite cost
  std::vector<double> u_, v_, minv_;
  std::vector<int> p_, way_, col_of_row_;
  std::vector<char> used_;
  std::vector<Entry> entries_;
  std::vector<char> row_taken_, col_taken_;
};

}  // namespace pnlidar::assignment
