#pragma once

// The reference implementations on PCL 1.13, as the authors coded them
// (object3d_detector_ol.cpp): pcl::EuclideanClusterExtraction<PointXYZ> with a
// pcl::search::KdTree (sorted results, the default) passed in with setSearchMethod(), and for
// adaptive clustering one extraction per ring with setIndices(ring), so the tree is built
// on the ring's points. PCL stays inside the library: this header includes none of it.

#include <memory>

#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/types.h"

namespace pnlidar::clustering {

class PclEuclidean {
 public:
  // sorted_tree = false lets EuclideanClusterExtraction make its own (unsorted) KdTree, PCL's
  // fastest configuration; same partition (a benchmark baseline).
  explicit PclEuclidean(bool sorted_tree = true);
  ~PclEuclidean();
  PclEuclidean(PclEuclidean&&) noexcept;
  PclEuclidean& operator=(PclEuclidean&&) noexcept;
  void cluster(const CloudView& cloud, double tolerance, const SizeLimits& limits, Clusters& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class PclAdaptive {
 public:
  explicit PclAdaptive(bool sorted_tree = true);
  ~PclAdaptive();
  PclAdaptive(PclAdaptive&&) noexcept;
  PclAdaptive& operator=(PclAdaptive&&) noexcept;
  // With merge_ring_borders each ring is extracted without size limits, clusters of
  // different rings are joined when a radius search (ring a's tolerance, tree on all points
  // of the outer rings) from a ring-a point finds one of theirs, and the limits apply last.
  void cluster(const CloudView& cloud, const AdaptiveConfig& config, Clusters& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::clustering
