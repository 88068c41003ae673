// filters.ground_patch: local-plane ground removal on a concentric zone model (Patchwork-style).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/filters/patch_ground.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

class GroundPatchStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ground removal by local planes (Patchwork-style): PCA planes in range x azimuth bins, rejected when "
          "tilted, rough or not continuing the ground; the sensor height is estimated every scan")
        .category(Category::Filter);
    c.input<PointCloud>("cloud", "a scan, or a cloud derived from one (rings not needed)");
    c.output<PointCloud>("cloud", "the non-ground points; source_index maps them to the original scan");
    c.output<PointCloud>("ground", "the ground points; source_index maps them to the original scan");
    c.param("zone_edges", std::vector<double>{0.5, 4, 10, 25, 80}).length(5, 5).unit("m")
        .doc("horizontal ranges bounding the 4 zones (increasing); points outside are never ground");
    c.param("zone_rings", std::vector<std::int64_t>{2, 4, 4, 4}).length(4, 4)
        .doc("rings (equal range steps) per zone, each in [1, 1000]");
    c.param("zone_sectors", std::vector<std::int64_t>{16, 32, 54, 32}).length(4, 4)
        .doc("sectors (equal azimuth steps) per zone, each in [1, 3600]");
    c.param<std::int64_t>("min_points", 10).range(3, 100000).doc("a bin with fewer points is not fitted");
    c.param<std::int64_t>("lpr_points", 20).range(1, 100000)
        .doc("lowest points averaged into a bin's lowest point representative");
    c.param<std::int64_t>("iterations", 3).range(1, 100).doc("PCA plane fits per bin");
    c.param<double>("seed_threshold", 0.2).range(0, 10).unit("m").doc("seeds are the points below LPR + this");
    c.param<double>("distance_threshold", 0.125).range(0.005, 2).unit("m")
        .doc("inlier gate of the plane fit, and the widest ground band above a plane");
    c.param<double>("min_band", 0.03).range(0.001, 2).unit("m").doc("the narrowest ground band above a plane");
    c.param<double>("band_sigmas", 3).range(0.5, 20)
        .doc("ground band = this x the plane's robust residual sigma, clamped to [min_band, distance_threshold]");
    c.param<double>("uprightness", 0.707).above(0).at_most(1).doc("a ground plane's normal has n.z >= this (0.707: 45 deg)");
    c.param<double>("flatness", 0.05).above(0).unit("m").doc("a ground plane's robust residual sigma is at most this");
    c.param<double>("min_spread", 0.1).at_least(0).unit("m")
        .doc("a plane narrower than this (sqrt of the middle eigenvalue) is a strip: it keeps the reference normal");
    c.param<double>("max_step", 0.2).above(0).unit("m")
        .doc("a ground plane rises at most this above the ground nearer in, at the bin's inner edge (half for a strip)");
    c.param<double>("max_slope_deg", 10).range(0, 60).unit("deg")
        .doc("slope the ground may gain across skipped bins, added to max_step");
    c.param<double>("sensor_height", 0).at_least(0).unit("m")
        .doc("0: unknown, estimated every scan; > 0: a hint (estimates beyond height_tolerance of it are ignored)");
    c.param<double>("height_tolerance", 0.5).above(0).unit("m").doc("how far the estimated height may be from the hint");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    const auto edges = p.get<std::vector<double>>("zone_edges");
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (i == 0 && edges[0] < 0) issues.push_back({"zone_edges", "the first edge must be >= 0 m"});
      if (i > 0 && !(edges[i] > edges[i - 1])) issues.push_back({"zone_edges", "the edges must increase strictly"});
    }
    for (const char* name : {"zone_rings", "zone_sectors"}) {
      const std::int64_t hi = std::string(name) == "zone_rings" ? 1000 : 3600;
      for (std::int64_t v : p.get<std::vector<std::int64_t>>(name))
        if (v < 1 || v > hi) issues.push_back({name, "every entry must be in [1, " + std::to_string(hi) + "]"});
    }
    if (p.get<double>("min_band") > p.get<double>("distance_threshold"))
      issues.push_back({"min_band", "min_band must not exceed distance_threshold"});
  }

  void open(StageContext&, const Params& p) override {
    seg::PatchParams q;
    const auto edges = p.get<std::vector<double>>("zone_edges");
    const auto rings = p.get<std::vector<std::int64_t>>("zone_rings");
    const auto sectors = p.get<std::vector<std::int64_t>>("zone_sectors");
    for (std::size_t i = 0; i < 5; ++i) q.zone_edges[i] = edges[i];
    for (std::size_t i = 0; i < 4; ++i) q.zone_rings[i] = int(rings[i]), q.zone_sectors[i] = int(sectors[i]);
    q.min_points = std::size_t(p.get<std::int64_t>("min_points"));
    q.lpr_points = std::size_t(p.get<std::int64_t>("lpr_points"));
    q.iterations = int(p.get<std::int64_t>("iterations"));
    q.seed_threshold = p.get<double>("seed_threshold");
    q.distance_threshold = p.get<double>("distance_threshold");
    q.min_band = p.get<double>("min_band");
    q.band_sigmas = p.get<double>("band_sigmas");
    q.uprightness = p.get<double>("uprightness");
    q.flatness = p.get<double>("flatness");
    q.min_spread = p.get<double>("min_spread");
    q.max_step = p.get<double>("max_step");
    q.max_slope_deg = p.get<double>("max_slope_deg");
    q.sensor_height = p.get<double>("sensor_height");
    q.height_tolerance = p.get<double>("height_tolerance");
    ground_ = std::make_unique<seg::PatchGround>(q);
  }

  void process(FrameContext& f) override {
    const PointCloud& in = f.in<PointCloud>("cloud");
    ground_->classify(std::span<const Point>(in.points));
    const std::vector<std::uint8_t>& labels = ground_->labels();
    const std::size_t ground = ground_->ground_count();
    PointCloud& kept = start(f.emplace<PointCloud>("cloud"), in, in.points.size() - ground - ground_->dropped_count());
    PointCloud& removed = start(f.emplace<PointCloud>("ground"), in, ground);
    for (std::size_t i = 0; i < in.points.size(); ++i) {
      if (labels[i] == seg::PatchGround::kDropped) continue;  // a non-finite point goes nowhere
      PointCloud& to = labels[i] == seg::PatchGround::kGround ? removed : kept;
      to.points.push_back(in.points[i]);
      to.source_index.push_back(in.original_index(i));
    }
  }

 private:
  static PointCloud& start(PointCloud& out, const PointCloud& in, std::size_t size) {
    out.header = in.header;
    out.has_ring = in.has_ring;
    out.has_time = in.has_time;
    out.points.reserve(size);
    out.source_index.reserve(size);
    return out;
  }

  std::unique_ptr<seg::PatchGround> ground_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(filters_ground_patch, "Ground removal by local planes on a concentric zone model (Patchwork-style)") {
  registrar.add<pnlidar::plugins::GroundPatchStage>("filters.ground_patch");
}
