// clustering.euclidean: Euclidean clustering with one tolerance, the partition of PCL's
// EuclideanClusterExtraction, computed exactly by a voxel grid (fast) or by PCL itself (pcl).

#include <memory>
#include <string>

#include "cluster_output.h"
#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/clustering/pcl_clusterers.h"
#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

namespace cs = clustering_support;

class EuclideanClusterStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Euclidean clustering: connected components of points closer than `tolerance` "
          "(PCL EuclideanClusterExtraction's partition)")
        .category(Category::Clustering);
    c.input<PointCloud>("cloud", "points to cluster, e.g. with the ground removed");
    c.output<ClusterList>("clusters", "clusters as indices into the input cloud, smallest index first");
    c.param<double>("tolerance", 0.5)
        .above(0)
        .unit("m")
        .doc("points closer than this are neighbours (strictly closer: a pair exactly at it is not)");
    c.param("min_points", 5).at_least(1).doc("smallest cluster kept");
    c.param("max_points", 30000).at_least(1).doc("largest cluster kept");
    c.param("implementation", "fast")
        .choices({"fast", "pcl"})
        .doc("fast: exact voxel grid + union-find; pcl: pcl::EuclideanClusterExtraction (same partition)");
  }

  // Runs after the per-parameter checks; a parameter that failed them is absent.
  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.has("min_points") && p.has("max_points") &&
        p.get<std::int64_t>("max_points") < p.get<std::int64_t>("min_points"))
      issues.push_back({"max_points", "max_points must be >= min_points"});
  }

  void open(StageContext&, const Params& p) override {
    tolerance_ = p.get<double>("tolerance");
    limits_ = {std::size_t(p.get<std::int64_t>("min_points")), std::size_t(p.get<std::int64_t>("max_points"))};
    if (p.get<std::string>("implementation") == "pcl") pcl_ = std::make_unique<clustering::PclEuclidean>();
  }

  void process(FrameContext& f) override {
    const auto cloud = cs::input_cloud(f);
    const clustering::CloudView view = cs::view_of(*cloud);
    if (pcl_) pcl_->cluster(view, tolerance_, limits_, found_);
    else fast_.cluster(view, tolerance_, limits_, found_);
    cs::emit_clusters(f, cloud, found_);
  }

 private:
  double tolerance_ = 0.5;
  clustering::SizeLimits limits_;
  clustering::FastEuclidean fast_;  // keeps its buffers between frames
  std::unique_ptr<clustering::PclEuclidean> pcl_;
  clustering::Clusters found_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(clustering_euclidean, "Euclidean clustering (fast exact voxel grid, or PCL)") {
  registrar.add<pnlidar::plugins::EuclideanClusterStage>("clustering.euclidean");
}
