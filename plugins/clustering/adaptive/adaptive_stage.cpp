// clustering.adaptive: the adaptive clustering of Yan, Duckett & Bellotto (2020, Sec. 4.1):
// nested rings around the sensor, each clustered with its own Euclidean tolerance
// d*_i = Δd · i, ring radii from d* = 2 r tan(Θ/2). fast (exact voxel grid) or pcl (the
// authors' per-ring pcl::EuclideanClusterExtraction); both give the same partition.

#include <memory>
#include <string>

#include "cluster_output.h"
#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/pcl_clusterers.h"
#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

namespace cs = clustering_support;

class AdaptiveClusterStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Adaptive clustering (Yan et al. 2020): nested rings, tolerance growing with range")
        .category(Category::Clustering);
    c.input<PointCloud>("cloud", "points to cluster, e.g. with the ground removed");
    c.output<ClusterList>("clusters", "clusters as indices into the input cloud, smallest index first");
    c.param<double>("vertical_resolution_deg", 2.0)
        .above(0)
        .below(90)
        .unit("deg")
        .doc("Θ, the angle between adjacent laser rings: VLP-16 2.0, HDL-32E 1.33, HDL-64E 0.4");
    c.param<double>("delta_d", 0.1).above(0).unit("m").doc("Δd: tolerance step between rings (ring i: Δd·i)");
    c.param<double>("max_range", 40.0)
        .above(0)
        .at_most(10000)
        .unit("m")
        .doc("rings whose outer radius exceeds it are dropped, with their points");
    c.param("range_mode", "3d")
        .choices({"3d", "2d"})
        .doc("ring membership by 3-D range sqrt(x²+y²+z²) (the authors' code) or horizontal range");
    c.param("min_points", 5).at_least(1).doc("smallest cluster kept");
    c.param("max_points", 30000).at_least(1).doc("largest cluster kept");
    c.param("merge_ring_borders", false)
        .doc("join clusters cut by a ring border whose nearest points are closer than the inner ring's tolerance");
    c.param("implementation", "fast")
        .choices({"fast", "pcl"})
        .doc("fast: exact voxel grid + union-find; pcl: per-ring pcl::EuclideanClusterExtraction (same partition)");
  }

  // Runs after the per-parameter checks; a parameter that failed them is absent.
  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.has("vertical_resolution_deg") && p.has("delta_d") && p.has("max_range")) {
      const std::string problem = clustering::RingLayout::problem(
          p.get<double>("vertical_resolution_deg"), p.get<double>("delta_d"), p.get<double>("max_range"));
      if (!problem.empty())
        issues.push_back({problem.starts_with("vertical") ? "vertical_resolution_deg"
                          : problem.starts_with("delta_d") || problem.starts_with("the ring step") ? "delta_d"
                                                                                                  : "max_range",
                          problem});
    }
    if (p.has("min_points") && p.has("max_points") &&
        p.get<std::int64_t>("max_points") < p.get<std::int64_t>("min_points"))
      issues.push_back({"max_points", "max_points must be >= min_points"});
  }

  void open(StageContext& ctx, const Params& p) override {
    config_.rings = clustering::RingLayout(p.get<double>("vertical_resolution_deg"), p.get<double>("delta_d"),
                                           p.get<double>("max_range"));
    config_.range_mode = p.get<std::string>("range_mode") == "2d" ? clustering::RangeMode::k2d : clustering::RangeMode::k3d;
    config_.limits = {std::size_t(p.get<std::int64_t>("min_points")), std::size_t(p.get<std::int64_t>("max_points"))};
    config_.merge_ring_borders = p.get<bool>("merge_ring_borders");
    if (p.get<std::string>("implementation") == "pcl") pcl_ = std::make_unique<clustering::PclAdaptive>();
    std::string radii;
    for (double r : config_.rings.outer_radii()) radii += (radii.empty() ? "" : ", ") + std::to_string(int(r));
    ctx.log().debug("{} rings, outer radii {} m", config_.rings.size(), radii);
  }

  void process(FrameContext& f) override {
    const auto cloud = cs::input_cloud(f);
    const clustering::CloudView view = cs::view_of(*cloud);
    if (pcl_) pcl_->cluster(view, config_, found_);
    else fast_.cluster(view, config_, found_);
    cs::emit_clusters(f, cloud, found_);
  }

 private:
  clustering::AdaptiveConfig config_;
  clustering::FastAdaptive fast_;  // keeps its buffers between frames
  std::unique_ptr<clustering::PclAdaptive> pcl_;
  clustering::Clusters found_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(clustering_adaptive, "Adaptive clustering of Yan et al. 2020 (fast exact voxel grid, or PCL)") {
  registrar.add<pnlidar::plugins::AdaptiveClusterStage>("clustering.adaptive");
}
