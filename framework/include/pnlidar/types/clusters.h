#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "pnlidar/payload.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {

// The segments of one scan, as indices into `cloud` (the cloud that was clustered, which
// may be a ground-removed subset of the scan: see PointCloud::source_index).
//
// Stored flat (all clusters' indices one after another, `offsets` marking where each
// begins), so a frame with hundreds of clusters costs three allocations, not hundreds.
struct PNLIDAR_API ClusterList : Payload {
  PNLIDAR_PAYLOAD("pnlidar.ClusterList");
  nlohmann::json to_json() const override;
  FrameHeader header;
  std::shared_ptr<const PointCloud> cloud;
  std::vector<std::uint32_t> indices;            // into cloud->points
  std::vector<std::uint32_t> offsets{0};         // cluster k: [offsets[k], offsets[k+1])
  std::vector<Box3> boxes;                       // axis-aligned, sensor frame, per cluster
  std::vector<std::array<float, 3>> centroids;   // per cluster

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> points_of(std::size_t k) const {
    return {indices.data() + offsets[k], offsets[k + 1] - offsets[k]};
  }
  // Appends a cluster from indices into `cloud` and computes its box and centroid.
  void add(std::span<const std::uint32_t> members) {
    indices.insert(indices.end(), members.begin(), members.end());
    offsets.push_back(std::uint32_t(indices.size()));
    Box3 box{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
    double sum[3] = {0, 0, 0};
    for (std::uint32_t i : members) {
      const Point& p = cloud->points[i];
      const float xyz[3] = {p.x, p.y, p.z};
      for (int a = 0; a < 3; ++a) {
        box.min[a] = std::min(box.min[a], xyz[a]);
        box.max[a] = std::max(box.max[a], xyz[a]);
        sum[a] += xyz[a];
      }
    }
    const double n = members.empty() ? 1.0 : double(members.size());
    boxes.push_back(box);
    centroids.push_back({float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)});
  }
};

}  // namespace pnlidar
