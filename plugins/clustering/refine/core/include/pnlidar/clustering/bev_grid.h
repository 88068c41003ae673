#pragma once

// A sparse top-down grid over the points of one cluster: square cells, only the occupied
// ones stored, with each cell's point count and highest point. Cells are found by a dense
// index over the cluster's box, framed by one empty cell on every side so that the eight
// neighbours of any cell are read without bounds checks. The index is cleared cell by cell
// after use, not box by box, so a cluster spread over a whole hall (a ring of floor with
// people on it) costs what its points cost, at full resolution. Only a box beyond
// kMaxDenseCells (a stray return far away) falls back to an open-addressing hash. Both give
// the same cells and ids. Buffers are kept between builds: no allocation per frame once the
// largest cluster has been seen.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "pnlidar/clustering/types.h"

namespace pnlidar::refine {

// Grows a buffer to at least n elements and never shrinks it: a resize down and up again
// would fill the regrown part for nothing, cluster after cluster.
template <class T>
void grow(std::vector<T>& buffer, std::size_t n) {
  if (buffer.size() < n) buffer.resize(n);
}

// The diagonal of a box of a by b cells, in cells: exact squares of small integers, so the
// plain square root is as accurate as hypot and several times cheaper.
inline float cells_diagonal(int a, int b) { return std::sqrt(float(a) * float(a) + float(b) * float(b)); }

struct Box {
  float lo[3], hi[3];
  void add(float x, float y, float z) {
    lo[0] = x < lo[0] ? x : lo[0], hi[0] = x > hi[0] ? x : hi[0];
    lo[1] = y < lo[1] ? y : lo[1], hi[1] = y > hi[1] ? y : hi[1];
    lo[2] = z < lo[2] ? z : lo[2], hi[2] = z > hi[2] ? z : hi[2];
  }
};

class BevGrid {
 public:
  static constexpr std::int32_t kNone = -1;
  static constexpr std::size_t kMaxDenseCells = std::size_t(1) << 21;  // 8 MB of index

  // Bins `members` (indices into `cloud`; `box` their bounds). Cell ids are given in the
  // order in which the members first reach them, so the same members in the same order
  // give the same grid.
  void build(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float cell, const Box& box);

  float cell() const { return cell_; }
  std::size_t cells() const { return cells_; }
  int column(std::size_t c) const { return column_[c]; }
  int row(std::size_t c) const { return row_[c]; }
  // The occupied cell at (column(c) + dc, row(c) + dr), or kNone.
  std::int32_t neighbour(std::size_t c, int dc, int dr) const { return lookup(column_[c] + dc, row_[c] + dr); }
  std::int32_t lookup(int col, int row) const {
    if (col < 0 || row < 0) return kNone;
    if (dense_mode_) return col < columns_ && row < rows_ ? dense_[dense_position(col, row)] : kNone;
    const std::uint64_t k = key(col, row);
    const std::size_t mask = table_keys_.size() - 1;
    for (std::size_t s = slot_of(k);; s = (s + 1) & mask) {
      if (table_keys_[s] == k) return table_ids_[s];
      if (table_keys_[s] == kEmptyKey) return kNone;
    }
  }
  // The occupied ones among the 8 neighbours of cell c, in the order of kOffsets. Built for
  // every cell on first use after a build, as one list: the steps that walk the grid then
  // loop over real neighbours only, with no test for an empty one.
  static constexpr int kOffsets[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  std::span<const std::uint32_t> adjacent(std::size_t c) const {
    if (!adjacency_ready_) fill_adjacency();
    return {adjacent_.data() + adjacent_begin_[c], adjacent_begin_[c + 1] - adjacent_begin_[c]};
  }

  // How many of the members fall in cell c.
  std::uint32_t count(std::size_t c) const { return count_[c]; }
  float zmax(std::size_t c) const { return zmax_[c]; }
  std::size_t cell_of(std::size_t member_position) const { return cell_of_[member_position]; }
  // Every cell id, ascending.
  std::span<const std::uint32_t> occupied_cells() const { return {ids_.data(), cells()}; }
  float min_z() const { return min_z_; }
  // Distance between the centres of two cells.
  float distance(std::size_t a, std::size_t b) const;

 private:
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t(0);
  void fill_adjacency() const;
  static std::uint64_t key(int col, int row) { return (std::uint64_t(std::uint32_t(col)) << 32) | std::uint32_t(row); }
  std::size_t slot_of(std::uint64_t k) const { return std::size_t((k * 0x9E3779B97F4A7C15ull) >> shift_); }

  void bin_dense(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float inverse);
  void bin_hashed(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, float inverse);
  std::uint32_t find_or_add(int col, int row, float z);  // hash mode
  // Where cell (col, row) sits in the framed dense index.
  std::size_t dense_position(int col, int row) const {
    return std::size_t(row + 1) * std::size_t(stride_) + std::size_t(col + 1);
  }
  void clear_dense();

  float cell_ = 0, x0_ = 0, y0_ = 0, min_z_ = 0;
  int shift_ = 63, columns_ = 0, rows_ = 0, stride_ = 0;
  bool dense_mode_ = false;
  std::vector<std::int32_t> dense_;        // per framed box cell: its id, or kNone
  std::vector<std::uint64_t> table_keys_;  // hash table: cell key, or kEmptyKey
  std::vector<std::int32_t> table_ids_;
  // Per cell, the first cells_ of each (buffers that only grow).
  std::size_t cells_ = 0;
  std::vector<int> column_, row_;
  std::vector<float> zmax_;
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> cell_of_;     // per member position
  std::vector<std::uint32_t> ids_;         // 0, 1, 2, ...
  mutable std::vector<std::uint32_t> adjacent_, adjacent_begin_;  // adjacency lists, one after another
  mutable bool adjacency_ready_ = false;
};

}  // namespace pnlidar::refine
