#pragma once

// What the clustering stage adapters share: a view of a PointCloud for the cores, and the
// ClusterList they emit. Header-only, framework-side (the cores never see pnlidar types).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "pnlidar/clustering/types.h"
#include "pnlidar/stage.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins::clustering_support {

inline clustering::CloudView view_of(const PointCloud& cloud) {
  static_assert(sizeof(Point) % sizeof(float) == 0 && offsetof(Point, x) == 0 && offsetof(Point, y) == 4 &&
                offsetof(Point, z) == 8);
  if (cloud.points.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("a cloud of " + std::to_string(cloud.points.size()) +
                             " points is more than 32-bit cluster indices can address");
  return {cloud.points.empty() ? nullptr : &cloud.points.front().x, cloud.points.size(), sizeof(Point) / sizeof(float)};
}

// Emits `found` on port "clusters": cloud = the input itself, header = `header` (by default
// the cloud's).
inline void emit_clusters(FrameContext& f, const std::shared_ptr<const PointCloud>& cloud,
                          const clustering::Clusters& found, const FrameHeader* header = nullptr) {
  ClusterList& out = f.emplace<ClusterList>("clusters");
  out.header = header ? *header : cloud->header;
  out.cloud = cloud;
  out.indices.reserve(found.indices.size());
  out.offsets.reserve(found.size() + 1);
  out.boxes.reserve(found.size());
  out.centroids.reserve(found.size());
  for (std::size_t k = 0; k < found.size(); ++k) out.add(found.members(k));
}

// The input cloud (the port is required: the framework runs the stage only when it arrived).
inline std::shared_ptr<const PointCloud> input_cloud(FrameContext& f) {
  auto cloud = f.in_ptr<PointCloud>("cloud");
  if (!cloud) throw std::runtime_error("no point cloud on input 'cloud'");
  return cloud;
}

}  // namespace pnlidar::plugins::clustering_support
