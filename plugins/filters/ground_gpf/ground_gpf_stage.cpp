// filters.ground_gpf: Zermas et al. Ground Plane Fitting as a pipeline stage.

#include <memory>
#include <string>

#include "pnlidar/filters/ground_plane_fit.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

class GroundGpfStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ground removal by Ground Plane Fitting (Zermas et al. 2017): iterated least-squares planes in slices along x")
        .category(Category::Filter);
    c.input<PointCloud>("cloud", "a scan, or a cloud derived from one (rings not needed)");
    c.output<PointCloud>("cloud", "the non-ground points; source_index maps them to the original scan");
    c.param<std::int64_t>("segments", 3).range(1, 1000).doc("N_segs: slices of equal width along x, each with its own plane");
    c.param<std::int64_t>("iterations", 3).range(1, 100).doc("N_iter: plane fits per slice");
    c.param<std::int64_t>("lpr_points", 20).at_least(1).doc("N_LPR: lowest points averaged into the lowest point representative");
    c.param<double>("seed_threshold", 0.4).at_least(0).unit("m").doc("Th_seeds: seeds are the points below LPR + this");
    c.param<double>("distance_threshold", 0.2).above(0).unit("m")
        .doc("Th_dist: points below the plane or less than this above it are ground");
    c.param<double>("sensor_height", 0.8).above(0).unit("m")
        .doc("sensor above the floor; points below -1.5 x this (mirror reflections) are never seeds");
  }

  void open(StageContext&, const Params& p) override {
    seg::GpfParams params;
    params.segments = int(p.get<std::int64_t>("segments"));
    params.iterations = int(p.get<std::int64_t>("iterations"));
    params.lpr_points = std::size_t(p.get<std::int64_t>("lpr_points"));
    params.seed_threshold = p.get<double>("seed_threshold");
    params.distance_threshold = p.get<double>("distance_threshold");
    params.sensor_height = p.get<double>("sensor_height");
    fit_ = std::make_unique<seg::GroundPlaneFit>(params);
  }

  void process(FrameContext& f) override {
    const PointCloud& in = f.in<PointCloud>("cloud");
    fit_->classify(std::span<const Point>(in.points));
    const std::vector<std::uint8_t>& ground = fit_->ground();
    auto& out = f.emplace<PointCloud>("cloud");
    out.header = in.header;
    out.has_ring = in.has_ring;
    out.has_time = in.has_time;
    const std::size_t kept = in.points.size() - fit_->ground_count();
    out.points.reserve(kept);
    out.source_index.reserve(kept);
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (!ground[i]) {
        out.points.push_back(in.points[i]);
        out.source_index.push_back(in.original_index(i));
      }
  }

 private:
  std::unique_ptr<seg::GroundPlaneFit> fit_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(filters_ground_gpf, "Ground removal by Ground Plane Fitting (Zermas et al. 2017)") {
  registrar.add<pnlidar::plugins::GroundGpfStage>("filters.ground_gpf");
}
