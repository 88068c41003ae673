// clustering.depth: Bogoslavskyi & Stachniss range-image clustering as a pipeline stage.

#include <memory>
#include <stdexcept>
#include <string>

#include "pnlidar/clustering/depth_clusterer.h"
#include "pnlidar/range_image/range_image.h"
#include "pnlidar/plugin.h"
#include "range_image_stage.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

class DepthClusterStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Depth clustering on a range image (Bogoslavskyi & Stachniss 2016): neighbours join when the angle beta > angle_deg")
        .category(Category::Clustering);
    c.input<PointCloud>("cloud", "the points to cluster (usually ground removed); needs rings");
    c.output<ClusterList>("clusters", "the clusters, as indices into the input cloud");
    c.param<double>("angle_deg", 10.0).above(0).below(90).unit("deg")
        .doc("separation angle theta: neighbouring pixels are one object when beta > theta");
    c.param<std::int64_t>("min_points", 5).at_least(1).doc("clusters with fewer points are dropped");
    c.param<std::int64_t>("max_points", 30000).at_least(1).doc("clusters with more points are dropped");
    c.param<std::int64_t>("neighbour_rows", 1).range(1, 16)
        .doc("rows searched below/above for the nearest occupied pixel (1: the paper's 4-neighbourhood)");
    c.param<std::int64_t>("neighbour_cols", 1).range(1, 64)
        .doc("columns searched left/right for the nearest occupied pixel (1: the paper's 4-neighbourhood)");
    c.param<std::int64_t>("columns", 0).range(0, 100000)
        .doc("azimuth bins of the range image; 0 = from the sensor in the header (vlp16 1800, hdl64e 2083, ...; unknown 1800)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.get<std::int64_t>("min_points") > p.get<std::int64_t>("max_points"))
      issues.push_back({"min_points", "min_points must not exceed max_points"});
    if (p.get<std::int64_t>("columns") == 1) issues.push_back({"columns", "a range image needs at least 2 columns"});
  }

  void open(StageContext&, const Params& p) override {
    seg::DepthClusterParams params;
    params.angle_deg = p.get<double>("angle_deg");
    params.min_points = std::size_t(p.get<std::int64_t>("min_points"));
    params.max_points = std::size_t(p.get<std::int64_t>("max_points"));
    params.neighbour_rows = int(p.get<std::int64_t>("neighbour_rows"));
    params.neighbour_cols = int(p.get<std::int64_t>("neighbour_cols"));
    columns_ = int(p.get<std::int64_t>("columns"));
    clusterer_ = std::make_unique<seg::DepthClusterer>(params);
  }

  void close(StageContext& ctx) override { impossible_.close(ctx); }

  void process(FrameContext& f) override {
    auto cloud = range_image_stage::ringed_cloud(f, "clustering.depth", "build its range image");
    if (cloud->points.empty()) return range_image_stage::emit(f, cloud, nullptr);
    clusterer_->segment(std::span<const Point>(cloud->points), seg::resolve_columns(columns_, cloud->header.sensor));
    impossible_.after(f, clusterer_->image());
    range_image_stage::emit(f, cloud, &clusterer_->clusters());
  }


 private:
  int columns_ = 0;
  range_image_stage::ImpossibleRings impossible_;
  std::unique_ptr<seg::DepthClusterer> clusterer_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(clustering_depth, "Depth clustering on a range image (Bogoslavskyi & Stachniss 2016)") {
  registrar.add<pnlidar::plugins::DepthClusterStage>("clustering.depth");
}
