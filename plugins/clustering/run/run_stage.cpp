// clustering.run: Zermas et al. Scan Line Run clustering as a pipeline stage.

#include <memory>
#include <stdexcept>
#include <string>

#include "pnlidar/clustering/scan_line_run.h"
#include "pnlidar/plugin.h"
#include "range_image_stage.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::plugins {

class RunClusterStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Scan Line Run clustering (Zermas et al. 2017): runs along each ring, merged with the ring below")
        .category(Category::Clustering);
    c.input<PointCloud>("cloud", "the non-ground points to cluster; needs rings");
    c.output<ClusterList>("clusters", "the clusters, as indices into the input cloud");
    c.param<double>("run_threshold", 0.5).above(0).unit("m")
        .doc("Th_run: consecutive points of a scan line closer than this are one run");
    c.param<double>("merge_threshold", 1.0).above(0).unit("m")
        .doc("Th_merge: a point closer than this to its neighbour in the scan line below joins that run");
    c.param<std::int64_t>("min_points", 2).at_least(1).doc("clusters with fewer points are dropped (Table 4: 2)");
    c.param<std::int64_t>("max_points", 30000).at_least(1).doc("clusters with more points are dropped");
    c.param<std::int64_t>("merge_window", 2).range(0, 64)
        .doc("columns either side of a point's azimuth searched in the scan line below");
    c.param<std::int64_t>("columns", 0).range(0, 100000)
        .doc("azimuth bins of the range image; 0 = from the sensor in the header (vlp16 1800, hdl64e 2083, ...; unknown 1800)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.get<std::int64_t>("min_points") > p.get<std::int64_t>("max_points"))
      issues.push_back({"min_points", "min_points must not exceed max_points"});
    if (p.get<std::int64_t>("columns") == 1) issues.push_back({"columns", "a range image needs at least 2 columns"});
  }

  void open(StageContext&, const Params& p) override {
    seg::RunClusterParams params;
    params.run_threshold = p.get<double>("run_threshold");
    params.merge_threshold = p.get<double>("merge_threshold");
    params.min_points = std::size_t(p.get<std::int64_t>("min_points"));
    params.max_points = std::size_t(p.get<std::int64_t>("max_points"));
    params.merge_window = int(p.get<std::int64_t>("merge_window"));
    columns_ = int(p.get<std::int64_t>("columns"));
    clusterer_ = std::make_unique<seg::ScanLineRun>(params);
  }

  void close(StageContext& ctx) override { impossible_.close(ctx); }

  void process(FrameContext& f) override {
    auto cloud = range_image_stage::ringed_cloud(f, "clustering.run", "walk its scan lines");
    if (cloud->points.empty()) return range_image_stage::emit(f, cloud, nullptr);
    clusterer_->segment(std::span<const Point>(cloud->points), seg::resolve_columns(columns_, cloud->header.sensor));
    impossible_.after(f, clusterer_->image());
    range_image_stage::emit(f, cloud, &clusterer_->clusters());
  }


 private:
  int columns_ = 0;
  range_image_stage::ImpossibleRings impossible_;
  std::unique_ptr<seg::ScanLineRun> clusterer_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(clustering_run, "Scan Line Run clustering (Zermas et al. 2017)") {
  registrar.add<pnlidar::plugins::RunClusterStage>("clustering.run");
}
