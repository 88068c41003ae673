#include "pnlidar/clustering/pcl_clusterers.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

namespace pnlidar::clustering {

namespace {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;

void fill(const CloudView& view, PclCloud& cloud) {
  cloud.resize(view.size);
  for (std::size_t i = 0; i < view.size; ++i) cloud[i] = pcl::PointXYZ(view.x(i), view.y(i), view.z(i));
  cloud.width = std::uint32_t(view.size);
  cloud.height = 1;  // never organised: EC would pick OrganizedNeighbor
  cloud.is_dense = true;
}

unsigned int clamp_limit(std::size_t n) {
  return n > std::numeric_limits<unsigned int>::max() ? std::numeric_limits<unsigned int>::max()
                                                      : static_cast<unsigned int>(n);
}

// One EuclideanClusterExtraction, the authors' way.
void extract(const PclCloud::ConstPtr& cloud, const pcl::IndicesConstPtr& indices, double tolerance,
             std::size_t min_points, std::size_t max_points, bool sorted_tree,
             std::vector<pcl::PointIndices>& clusters) {
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(clamp_limit(min_points));
  ec.setMaxClusterSize(clamp_limit(max_points));
  if (sorted_tree) ec.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ec.setInputCloud(cloud);
  if (indices) ec.setIndices(indices);
  ec.extract(clusters);
}

// Canonical order: members ascending (PCL sorts each cluster), clusters by smallest member.
void canonical(std::vector<std::vector<std::uint32_t>>& sets, Clusters& out) {
  for (auto& s : sets) std::sort(s.begin(), s.end());
  std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  out.clear();
  for (const auto& s : sets) {
    out.indices.insert(out.indices.end(), s.begin(), s.end());
    out.offsets.push_back(std::uint32_t(out.indices.size()));
  }
}

}  // namespace

struct PclEuclidean::Impl {
  bool sorted_tree = true;
  PclCloud::Ptr cloud{new PclCloud};
};

PclEuclidean::PclEuclidean(bool sorted_tree) : impl_(std::make_unique<Impl>()) { impl_->sorted_tree = sorted_tree; }
PclEuclidean::~PclEuclidean() = default;
PclEuclidean::PclEuclidean(PclEuclidean&&) noexcept = default;
PclEuclidean& PclEuclidean::operator=(PclEuclidean&&) noexcept = default;

void PclEuclidean::cluster(const CloudView& view, double tolerance, const SizeLimits& limits, Clusters& out) {
  out.clear();
  if (view.size == 0) return;
  fill(view, *impl_->cloud);
  std::vector<pcl::PointIndices> found;
  extract(impl_->cloud, nullptr, tolerance, limits.min_points, limits.max_points, impl_->sorted_tree, found);
  std::vector<std::vector<std::uint32_t>> sets;
  for (const auto& c : found) sets.emplace_back(c.indices.begin(), c.indices.end());
  canonical(sets, out);
}

struct PclAdaptive::Impl {
  bool sorted_tree = true;
  PclCloud::Ptr cloud{new PclCloud};
};

PclAdaptive::PclAdaptive(bool sorted_tree) : impl_(std::make_unique<Impl>()) { impl_->sorted_tree = sorted_tree; }
PclAdaptive::~PclAdaptive() = default;
PclAdaptive::PclAdaptive(PclAdaptive&&) noexcept = default;
PclAdaptive& PclAdaptive::operator=(PclAdaptive&&) noexcept = default;

void PclAdaptive::cluster(const CloudView& view, const AdaptiveConfig& config, Clusters& out) {
  out.clear();
  if (view.size == 0) return;
  const RingLayout& layout = config.rings;
  fill(view, *impl_->cloud);
  const PclCloud::ConstPtr cloud = impl_->cloud;

  // Ring membership (the same rule as the fast path: it is not part of what is compared).
  RingAssignment rings;
  rings.assign(view, layout, config.range_mode);

  const bool merge = config.merge_ring_borders;
  const std::size_t min_points = merge ? 1 : config.limits.min_points;
  const std::size_t max_points = merge ? std::numeric_limits<std::size_t>::max() : config.limits.max_points;

  std::vector<std::vector<std::uint32_t>> sets;
  std::vector<std::int32_t> cluster_of(view.size, -1);
  for (std::size_t k = 0; k < layout.size(); ++k) {
    const auto items = rings.ring(k);
    if (items.size() < min_points || items.empty()) continue;  // no cluster can reach min_points
    pcl::IndicesPtr indices(new pcl::Indices(items.begin(), items.end()));
    std::vector<pcl::PointIndices> found;
    extract(cloud, indices, layout.tolerance(k), min_points, max_points, impl_->sorted_tree, found);
    for (const auto& c : found) {
      for (auto i : c.indices) cluster_of[std::size_t(i)] = std::int32_t(sets.size());
      sets.emplace_back(c.indices.begin(), c.indices.end());
    }
  }

  if (merge) {
    // Union-find over the ring clusters.
    std::vector<std::size_t> parent(sets.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t a) {
      while (parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    for (std::size_t a = 0; a + 1 < layout.size(); ++a) {
      const auto inner = rings.ring(a);
      if (inner.empty() || rings.begin[a + 1] == rings.begin[layout.size()]) continue;
      // Every point of every outer ring: no shortcut in the reference.
      pcl::IndicesPtr outer(new pcl::Indices(rings.items.begin() + rings.begin[a + 1], rings.items.end()));
      pcl::search::KdTree<pcl::PointXYZ> tree(false);
      tree.setInputCloud(cloud, outer);
      // The radius EuclideanClusterExtraction would use for ring a's tolerance.
      const double radius = static_cast<float>(layout.tolerance(a));
      pcl::Indices found;
      std::vector<float> d2;
      for (std::uint32_t p : inner) {
        if (tree.radiusSearch((*cloud)[p], radius, found, d2) <= 0) continue;
        for (auto q : found) {
          const std::size_t x = find(std::size_t(cluster_of[p])), y = find(std::size_t(cluster_of[std::size_t(q)]));
          if (x != y) parent[std::max(x, y)] = std::min(x, y);
        }
      }
    }
    std::vector<std::vector<std::uint32_t>> merged(sets.size());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      auto& into = merged[find(s)];
      into.insert(into.end(), sets[s].begin(), sets[s].end());
    }
    sets.clear();
    for (auto& m : merged)
      if (!m.empty() && config.limits.accepts(m.size())) sets.push_back(std::move(m));
  }
  canonical(sets, out);
}

}  // namespace pnlidar::clustering
