#pragma once

// What the range-image clustering stages (clustering.depth, clustering.run) share on the
// framework side: the ring check on their input and the ClusterList they emit.

#include <memory>
#include <stdexcept>
#include <string>

#include "pnlidar/range_image/cluster_assembly.h"
#include "pnlidar/range_image/range_image.h"
#include "pnlidar/stage.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins::range_image_stage {

// The input cloud, which must carry rings; `needs` says what the stage uses them for.
inline std::shared_ptr<const PointCloud> ringed_cloud(FrameContext& f, const std::string& stage_type,
                                                      const std::string& needs) {
  std::shared_ptr<const PointCloud> cloud = f.in_ptr<PointCloud>("cloud");
  if (!cloud) throw std::runtime_error(stage_type + ": nothing arrived on input 'cloud'");
  if (!cloud->has_ring && !cloud->points.empty())
    throw std::runtime_error(stage_type + " needs each point's ring (laser index) to " + needs +
                             ", and this cloud has none (PointCloud::has_ring is false): use a source that "
                             "provides rings, or another clusterer");
  return cloud;
}

// Points whose ring cannot be the scan's (RangeImage::impossible_rings): left out of the
// image, counted, warned about once, and the total said at close.
struct ImpossibleRings {
  std::uint64_t points = 0;
  void after(FrameContext& f, const seg::RangeImage& image) {
    if (image.impossible_rings() == 0) return;
    if (points == 0)
      f.stage().log().warn("frame {}: {} point{} with a ring this scan cannot have (up to {}) left out (a corrupt ring "
                           "value; logged once, the total at the end)",
                           f.index(), image.impossible_rings(), image.impossible_rings() == 1 ? "" : "s",
                           image.largest_impossible_ring());
    points += image.impossible_rings();
  }
  void close(StageContext& ctx) const {
    if (points > 0) ctx.log().warn("{} points with impossible rings were left out in all", points);
  }
};

// Emits `found` on port "clusters": cloud = the input itself, header = the cloud's header.
inline void emit(FrameContext& f, const std::shared_ptr<const PointCloud>& cloud, const seg::ClusterAssembler* found) {
  auto& out = f.emplace<ClusterList>("clusters");
  out.header = cloud->header;
  out.cloud = cloud;
  if (!found) return;
  out.indices.reserve(found->indices().size());
  out.offsets.reserve(found->size() + 1);
  out.boxes.reserve(found->size());
  out.centroids.reserve(found->size());
  for (std::size_t k = 0; k < found->size(); ++k) out.add(found->cluster(k));
}

}  // namespace pnlidar::plugins::range_image_stage
