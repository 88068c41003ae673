#pragma once

// Repairs the clusters of any clusterer (clustering.refine's core, framework-free):
//   1. ground residue: floor returns left by the ground filter are taken out of a cluster;
//   2. split: a cluster wider than a person is cut at the saddles of its top-down height map
//      (one part per prominent peak: people side by side, a person beside a wall or a car),
//      and a part that is still too wide keeps only the body column under a head (a person
//      pushing a trolley, standing at a desk);
//   3. join: pieces of one person (torso and legs, the two sides of a ring border) become one
//      cluster when together they still fit a person.
// Output clusters are indices into the same cloud, in canonical order (members ascending,
// clusters by their smallest member). Deterministic: the same input gives the same output.

#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "pnlidar/clustering/bev_grid.h"
#include "pnlidar/clustering/types.h"
#include "pnlidar/clustering/refine_config.h"

namespace pnlidar::refine {

struct RefineStats {
  std::size_t clusters_in = 0, clusters_out = 0;
  std::size_t non_finite_points = 0;  // dropped
  std::size_t residue_points = 0;     // taken out as ground residue
  std::size_t split_clusters = 0;     // input clusters cut into several objects
  std::size_t body_cuts = 0;          // parts cut to a head's body column
  std::size_t joins = 0;              // pairs of pieces joined
  void add(const RefineStats& o);
};

class ClusterRefiner {
 public:
  explicit ClusterRefiner(RefineConfig config = {});
  const RefineConfig& config() const { return config_; }

  // `in` indexes `cloud`; every index must be < cloud.size (throws std::out_of_range).
  // Points with a non-finite coordinate are dropped from their cluster.
  void refine(const clustering::CloudView& cloud, const clustering::Clusters& in, clustering::Clusters& out) {
    refine(cloud, in.indices, in.offsets, out);
  }
  // The same on a flat list: cluster k is indices[offsets[k], offsets[k+1]).
  void refine(const clustering::CloudView& cloud, std::span<const std::uint32_t> indices,
              std::span<const std::uint32_t> offsets, clustering::Clusters& out);
  const RefineStats& last_stats() const { return stats_; }

 private:
  struct Part {
    std::uint32_t begin = 0, end = 0;  // in part_points_
    float lo[3], hi[3];
    bool residue = false;              // ground residue: never joined
    bool too_wide = false;             // its cells alone span more than a person: never joined, no box kept
  };

  // The box, the sum of x, y and the count of a cluster's finite points.
  struct Extent {
    Box box;
    double sx = 0, sy = 0;
    std::size_t finite = 0;
  };
  static Extent measure(const clustering::CloudView& cloud, std::span<const std::uint32_t> given, std::size_t k);
  void split_cluster(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, const Extent& extent);
  std::size_t mark_residue();
  std::size_t keep_wide_residue();
  void label_components(bool residue_cells, std::int32_t& next_label);
  void split_body(std::int32_t& next_label);
  void watershed_component(std::span<const std::uint32_t> cells, std::int32_t& next_label);
  void bucket_cells(std::int32_t first, std::int32_t end);
  std::span<const std::uint32_t> bucket(std::int32_t first, std::int32_t label) const;
  void cut_wide_parts(std::int32_t& next_label);
  bool cut_to_head(std::int32_t label, std::int32_t& next_label);
  void absorb_small_parts(std::int32_t first_label, std::int32_t end_label);
  void emit_parts(const clustering::CloudView& cloud, std::span<const std::uint32_t> members,
                  std::int32_t body_label, std::int32_t end_label);
  bool one_label() const;  // every cell in one part
  void emit_whole(std::span<const std::uint32_t> members, const Box& box);
  void emit_body(const clustering::CloudView& cloud, std::span<const std::uint32_t> members);
  void join_parts();
  template <class IsCandidate>
  void collect_join_pairs(const IsCandidate& candidate);  // into pairs_ (join.cpp)
  bool joinable(const Part& a, const Part& b, float& gap) const;
  void write_output(clustering::Clusters& out);

  void footprint_widths(std::span<const std::uint32_t> cells, std::span<const std::uint32_t> begin);
  float body_box_diagonal() const;
  std::int32_t find(std::int32_t c);

  RefineConfig config_;
  float ring_slope_ = 0;  // tan of the angle between rings
  RefineStats stats_;
  BevGrid grid_;
  // Per occupied grid cell: its part label (-1 none), whether it is ground residue, its
  // union-find parent in the watershed.
  std::vector<std::int32_t> label_;
  std::vector<std::uint8_t> residue_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> sorted_cells_, part_size_;
  std::vector<std::uint64_t> height_keys_;  // watershed: cells by height, as sortable keys
  std::vector<std::uint64_t> contacts_;
  std::vector<std::int32_t> into_;
  std::vector<std::uint32_t> peak_of_label_;  // watershed: the peak cell of each label
  std::int32_t peak_first_label_ = 0;
  std::int32_t residue_labels_ = 0;  // labels 0 .. residue_labels_ - 1 are residue patches
  // Second moments of a label's x, y, then its extent along the principal axis.
  struct Moments {
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    double mx = 0, my = 0, ux = 1, uy = 0, lo = 1e300, hi = -1e300;
    void add(double x, double y, double w) { n += w, sx += w * x, sy += w * y, sxx += w * x * x, syy += w * y * y, sxy += w * x * y; }
    void solve_axis();
    void project(double x, double y) {
      const double t = (x - mx) * ux + (y - my) * uy;
      lo = t < lo ? t : lo, hi = t > hi ? t : hi;
    }
    float extent() const { return n <= 0 ? 0.0f : float(hi - lo); }
  };
  std::vector<std::uint32_t> bucket_cells_, bucket_begin_, bucket_fill_;  // cells by label
  std::vector<std::uint32_t> component_cells_, component_begin_;         // label_components: its components
  std::vector<std::uint32_t> watershed_cells_, watershed_begin_;         // the body's components
  std::vector<float> widths_, component_widths_;
  std::vector<std::uint32_t> finite_;       // the current cluster's finite members
  std::vector<std::uint32_t> part_points_;  // every part's points, part after part
  std::vector<Part> parts_;
  std::vector<Box> part_boxes_;             // emit_parts: the box of each label
  std::vector<std::array<int, 4>> label_cells_span_;
  std::vector<std::uint8_t> needs_box_;  // emit_parts: min col, min row, max col, max row
  std::vector<std::int32_t> group_;         // join: union-find over parts
  std::vector<Part> group_box_;             // join: the box of each group, at its root
  std::vector<std::uint32_t> order_;
  std::vector<std::uint64_t> sort_keys_;     // write_output: (key << 32) | position
  clustering::Clusters staged_;             // output groups that had to be merged or sorted
  struct Output {
    std::size_t begin, end;  // in staged_.indices, or else in part_points_
    bool staged;
  };
  std::vector<Output> outputs_;
  struct JoinPair {
    float gap;
    std::uint32_t a, b;
  };
  std::vector<JoinPair> pairs_;             // join candidates
  std::vector<std::uint64_t> join_keys_;    // join: candidate parts by the bucket of their box's low corner
};

}  // namespace pnlidar::refine
