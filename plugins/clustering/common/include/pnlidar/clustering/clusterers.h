#pragma once

// The two clusterers, each in two implementations that give the same partition:
//   FastEuclidean / FastAdaptive   GridComponents (voxel grid + union-find), no PCL
//   PclEuclidean  / PclAdaptive    pcl::EuclideanClusterExtraction, the reference (pcl_clusterers.h)
// Output is canonical (types.h: members ascending, clusters by smallest member), so equal
// partitions give equal Clusters.

#include <cstdint>
#include <vector>

#include "pnlidar/clustering/grid_components.h"
#include "pnlidar/clustering/rings.h"
#include "pnlidar/clustering/types.h"

namespace pnlidar::clustering {

struct AdaptiveConfig {
  RingLayout rings{2.0, 0.1, 40.0};
  RangeMode range_mode = RangeMode::k3d;
  SizeLimits limits{5, 30000};
  // Join clusters of adjacent rings when a point of one lies within the inner (finer) ring's
  // tolerance of a point of the other, checked over all points; then apply the size limits.
  bool merge_ring_borders = false;
};

// The fast merge step compares, across the border after ring `a`, the points of ring a with
// range above R_a - band and the points of outer rings with range up to R_a + band, band
// being slightly above ring a's tolerance: a pair closer than the tolerance differs in range
// by less than that (triangle inequality), so no pair is missed.
double border_band(const RingLayout& rings, std::size_t a);

// Per point component ids -> canonical clusters within the size limits.
class ComponentAssembler {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  // component[i] in [0, id_bound) or kNone (point in no cluster).
  void assemble(const std::vector<std::uint32_t>& component, std::size_t id_bound, const SizeLimits& limits,
                Clusters& out);

 private:
  std::vector<std::uint32_t> count_, id_, cursor_;
};

class FastEuclidean {
 public:
  void cluster(const CloudView& cloud, double tolerance, const SizeLimits& limits, Clusters& out);
  GridComponents& engine() { return grid_; }

 private:
  GridComponents grid_;
  std::vector<std::uint32_t> component_;
  ComponentAssembler assembler_;
};

class FastAdaptive {
 public:
  void cluster(const CloudView& cloud, const AdaptiveConfig& config, Clusters& out);
  GridComponents& engine() { return grid_; }
  const RingAssignment& rings() const { return rings_; }

 private:
  std::uint32_t gfind(std::uint32_t a) {
    while (gparent_[a] != a) {
      gparent_[a] = gparent_[gparent_[a]];
      a = gparent_[a];
    }
    return a;
  }
  void gunite(std::uint32_t a, std::uint32_t b) {
    a = gfind(a);
    b = gfind(b);
    if (a < b) gparent_[b] = a;
    else if (b < a) gparent_[a] = b;
  }
  void merge_borders(const CloudView& cloud, const AdaptiveConfig& config);

  GridComponents grid_;
  RingAssignment rings_;
  std::vector<std::uint32_t> gid_;      // per point: global component id, or kNone
  std::vector<std::uint32_t> gparent_;  // union-find over global ids
  std::vector<std::uint32_t> band_, rep_;
  ComponentAssembler assembler_;
};

}  // namespace pnlidar::clustering
