#pragma once

// Exact Euclidean connected components of a set of points: two points are connected when a
// chain of neighbours joins them, neighbours being pairs with
// squared_distance(p, q) < squared_threshold(tolerance) (types.h): the graph PCL's
// EuclideanClusterExtraction walks with one radius search per point.
//
// How: points are binned into cubic cells of edge s slightly below sqrt(threshold / 3), so
// any two points of one cell are neighbours (a cell is a clique) and neighbours lie at most
// two cells apart along each axis. Cells are sorted by a packed (x, y, z) key (radix sort);
// vertical columns of cells are walked against their 12 forward neighbour columns with
// monotone cursors (no hash table), and each candidate cell pair is settled by a union-find
// check (already joined?), a box-distance test, and, if still open, float point-pair tests
// stopping at the first neighbour. Work is linear in the points for a fixed density; every
// buffer is kept between calls, so after warm-up a call allocates nothing.
//
// Degenerate spreads (a grid that would need more than 2^20 cells along an axis, e.g. a
// stray point kilometres away) are first cut at gaps wider than the tolerance along the
// widest axis; a part that cannot be cut is swept pairwise along that axis instead.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "pnlidar/clustering/types.h"

namespace pnlidar::clustering {

class GridComponents {
 public:
  static constexpr std::uint32_t kDefaultGridLimit = 1u << 20;

  // Components of the points cloud[subset[j]], j = 0 .. subset.size()-1.
  void run(const CloudView& cloud, std::span<const std::uint32_t> subset, double tolerance);
  // Components of all points of the cloud.
  void run(const CloudView& cloud, double tolerance);

  // After run(): a representative of subset position j's component, in [0, id_bound()).
  // Two positions share a representative exactly when they are connected.
  std::uint32_t component(std::size_t j) { return find(cell_of_[j]); }
  std::size_t id_bound() const { return parent_.size(); }

  // Testing hook: the largest number of cells along an axis before a part is cut or swept.
  void set_grid_limit(std::uint32_t cells_per_axis) {
    grid_limit_ = cells_per_axis < kDefaultGridLimit ? cells_per_axis : kDefaultGridLimit;
  }
  // Statistics of the last run, for tests and benchmarks.
  struct Stats {
    std::size_t cells = 0, grid_parts = 0, swept_parts = 0, pair_tests = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  struct Box {
    float lo[3], hi[3];
  };

  void run_positions(std::size_t m);
  void process_part(std::uint32_t b, std::uint32_t e);
  // How a part's cell coordinates pack into one 64-bit key: x, then y, then z bits.
  struct CellKeyLayout {
    int bits[3];
    int shift_y() const { return bits[2]; }
    int shift_x() const { return bits[1] + bits[2]; }
  };
  void grid_pass(std::uint32_t b, std::uint32_t e, const float lo[3], const double extent_cells[3]);
  // The steps of grid_pass, in order.
  void sort_into_cells(std::uint32_t b, std::uint32_t n, const float lo[3], const CellKeyLayout& layout);
  void make_cells(std::uint32_t b, std::uint32_t n);
  void make_columns(std::uint32_t first_cell, std::uint32_t end_cell, int shift_y);
  void link_neighbour_columns(const CellKeyLayout& layout);
  void sweep_pass(std::uint32_t b, std::uint32_t e, int axis);
  void sort_part(std::uint32_t b, std::uint32_t e, int axis);
  void radix_sort(std::size_t n, int bits);
  std::uint32_t new_cell(std::uint32_t first_soa);
  void link_columns(std::uint32_t c0, std::uint32_t c1, std::uint32_t d0, std::uint32_t d1,
                    std::uint64_t zmask);
  // Joins cells c (root rc) and d if they hold a neighbour pair; returns c's root after.
  std::uint32_t try_link(std::uint32_t c, std::uint32_t rc, std::uint32_t d);
  bool cells_linked(std::uint32_t c, std::uint32_t d);
  const float* coord(int axis) const { return axis == 0 ? lx_.data() : axis == 1 ? ly_.data() : lz_.data(); }

  std::uint32_t find(std::uint32_t a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  void unite_roots(std::uint32_t ra, std::uint32_t rb) {
    if (ra < rb) parent_[rb] = ra;
    else parent_[ra] = rb;
  }

  // Thresholds of the current run.
  float thr_ = 0, thr_reject_ = 0, thr_accept_ = 0;
  double link_bound_ = 0, cell_ = 0;
  std::uint32_t grid_limit_ = kDefaultGridLimit;
  Stats stats_;

  // Per subset position.
  std::vector<float> lx_, ly_, lz_;
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> work_;  // positions, grouped into parts
  std::vector<std::pair<std::uint32_t, std::uint32_t>> parts_;
  // Radix sort buffers (one part at a time).
  std::vector<std::uint64_t> keys_, keys_tmp_;
  std::vector<std::uint32_t> perm_, perm_tmp_;
  std::vector<std::uint32_t> histogram_;
  // Points in cell order (structure of arrays) and the cells.
  std::vector<float> sx_, sy_, sz_;
  std::vector<std::uint32_t> cell_begin_, cell_size_;
  std::vector<std::uint64_t> cell_key_;
  std::vector<Box> box_;
  std::vector<std::uint32_t> parent_;
  // Columns of the current grid pass.
  std::vector<std::uint64_t> col_key_;
  std::vector<std::uint32_t> col_begin_;
  std::vector<std::uint32_t> all_;  // 0 .. n-1, for run(cloud, tolerance)
};

}  // namespace pnlidar::clustering
