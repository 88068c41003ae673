#pragma once

// Optimal one-to-one assignment of rows to columns (the Hungarian method, in its O(n^2 m)
// shortest-augmenting-path form). Framework-free.

#include <cstddef>
#include <span>
#include <vector>

namespace pnlidar::eval {

class MinCostAssignment {
 public:
  // `cost` is rows x cols, row-major, every entry finite. Assigns min(rows, cols) pairs with
  // the least total cost and returns, for every row, its column (-1: left unassigned, which
  // happens only when rows > cols). The returned view stays valid until the next call.
  // Scratch buffers are kept between calls: once grown, solving allocates nothing.
  std::span<const int> solve(std::size_t rows, std::size_t cols, std::span<const double> cost);

 private:
  void solve_wide(std::size_t n, std::size_t m, bool transposed, std::span<const double> cost);

  std::vector<double> row_potential_, col_potential_, slack_;
  std::vector<std::size_t> row_of_col_, previous_col_;
  std::vector<char> visited_;
  std::vector<int> col_of_row_;
};

}  // namespace pnlidar::eval
