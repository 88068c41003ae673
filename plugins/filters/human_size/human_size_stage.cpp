// filters.human_size: keeps the clusters whose box could hold a person (eq. 3 of the paper).

#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/human_size.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar::plugins {

namespace {

seg::Interval interval(const Params& p, const char* name) {
  const auto v = p.get<std::vector<double>>(name);
  return {v.at(0), v.at(1)};
}

Box3 box_of(const PointCloud& cloud, std::span<const std::uint32_t> members) {
  Box3 box{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
  for (std::uint32_t i : members) {
    const Point& q = cloud.points.at(i);
    const float xyz[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
      box.min[std::size_t(a)] = std::min(box.min[std::size_t(a)], xyz[a]);
      box.max[std::size_t(a)] = std::max(box.max[std::size_t(a)], xyz[a]);
    }
  }
  return box;
}

}  // namespace

class HumanSizeStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Keeps the clusters of human size (eq. 3): x extent, y extent and height of the box within limits")
        .category(Category::Filter);
    c.input<ClusterList>("clusters", "clusters of any clusterer");
    c.output<ClusterList>("clusters", "the clusters kept, over the same cloud");
    c.param("width", std::vector<double>{0.2, 1.0}).length(2, 2).at_least(0).unit("m")
        .doc("[min, max] of w = max_x - min_x, the box's extent along x (forward), inclusive");
    c.param("depth", std::vector<double>{0.2, 1.0}).length(2, 2).at_least(0).unit("m")
        .doc("[min, max] of d = max_y - min_y, the box's extent along y (left), inclusive");
    c.param("height", std::vector<double>{0.2, 2.0}).length(2, 2).at_least(0).unit("m")
        .doc("[min, max] of h = max_z - min_z, inclusive");
    c.param<double>("max_min_z", 2.0).unit("m")
        .doc("the cluster's lowest point must be at most this high (the authors' cluster_min_z)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    for (const char* name : {"width", "depth", "height"}) {
      const auto v = p.get<std::vector<double>>(name);
      if (v.size() == 2 && v[0] > v[1])
        issues.push_back({name, std::string(name) + ": the minimum must not exceed the maximum"});
    }
  }

  void open(StageContext&, const Params& p) override {
    seg::HumanSizeLimits limits;
    limits.width = interval(p, "width");
    limits.depth = interval(p, "depth");
    limits.height = interval(p, "height");
    limits.max_min_z = p.get<double>("max_min_z");
    filter_ = seg::HumanSizeFilter(limits);
  }

  void process(FrameContext& f) override {
    const ClusterList& in = f.in<ClusterList>("clusters");
    if (in.offsets.empty() || in.offsets.front() != 0 || in.offsets.back() != in.indices.size() ||
        !std::is_sorted(in.offsets.begin(), in.offsets.end()))
      throw std::runtime_error("filters.human_size: the cluster list is malformed (its offsets do not delimit its indices)");
    auto& out = f.emplace<ClusterList>("clusters");
    out.header = in.header;
    out.cloud = in.cloud;
    // Boxes come with the list (ClusterList::add); a list built by hand may lack them.
    const bool has_boxes = in.boxes.size() == in.size();
    const bool has_centroids = in.centroids.size() == in.size();
    if ((!has_boxes || !has_centroids) && in.size() > 0 && !in.cloud)
      throw std::runtime_error("filters.human_size: the cluster list has no boxes and no cloud to compute them from");
    for (std::size_t k = 0; k < in.size(); ++k) {
      const auto members = in.points_of(k);
      const Box3 box = has_boxes ? in.boxes[k] : box_of(*in.cloud, members);
      if (!filter_.keeps(box.min, box.max)) continue;
      if (!has_centroids) {
        out.add(members);  // computes box and centroid from the points
        continue;
      }
      out.indices.insert(out.indices.end(), members.begin(), members.end());
      out.offsets.push_back(std::uint32_t(out.indices.size()));
      out.boxes.push_back(box);
      out.centroids.push_back(in.centroids[k]);
    }
  }

 private:
  seg::HumanSizeFilter filter_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(filters_human_size, "Human-size cluster filter (Yan et al. 2020, eq. 3)") {
  registrar.add<pnlidar::plugins::HumanSizeStage>("filters.human_size");
}
