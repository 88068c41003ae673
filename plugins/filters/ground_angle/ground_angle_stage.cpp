// filters.ground_angle: Bogoslavskyi & Stachniss range-image ground removal as a stage.

#include <memory>
#include <stdexcept>
#include <string>

#include "pnlidar/filters/angle_ground.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/range_image/range_image.h"

namespace pnlidar::plugins {

class GroundAngleStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ground removal on a range image (Bogoslavskyi & Stachniss): BFS over smoothed inclination angles from each column's lowest pixel")
        .category(Category::Filter);
    c.input<PointCloud>("cloud", "a scan, or a cloud derived from one; needs rings");
    c.output<PointCloud>("cloud", "the non-ground points; source_index maps them to the original scan");
    c.param<double>("angle_deg", 7.0).above(0).below(90).unit("deg")
        .doc("neighbouring ground pixels' smoothed inclinations differ by less than this");
    c.param<std::int64_t>("smooth_window", 5).range(1, 11)
        .doc("Savitzky-Golay window along each column: 5, 7, 9 or 11 (1: no smoothing)");
    c.param<double>("start_angle_deg", 30.0).above(0).at_most(90).unit("deg")
        .doc("a column's lowest pixel starts the ground when its inclination is below this");
    c.param<std::int64_t>("dilate_rows", 0).range(0, 8)
        .doc("pixels this many rows above/below a ground pixel become ground too (depth_clustering: 1)");
    c.param<std::int64_t>("columns", 0).range(0, 100000)
        .doc("azimuth bins of the range image; 0 = from the sensor in the header (vlp16 1800, hdl64e 2083, ...; unknown 1800)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    const std::int64_t w = p.get<std::int64_t>("smooth_window");
    if (w != 1 && w != 5 && w != 7 && w != 9 && w != 11)
      issues.push_back({"smooth_window", "smooth_window must be 1, 5, 7, 9 or 11, not " + std::to_string(w)});
    if (p.get<std::int64_t>("columns") == 1) issues.push_back({"columns", "a range image needs at least 2 columns"});
  }

  void open(StageContext&, const Params& p) override {
    seg::AngleGroundParams params;
    params.angle_deg = p.get<double>("angle_deg");
    params.smooth_window = int(p.get<std::int64_t>("smooth_window"));
    params.start_angle_deg = p.get<double>("start_angle_deg");
    params.dilate_rows = int(p.get<std::int64_t>("dilate_rows"));
    columns_ = int(p.get<std::int64_t>("columns"));
    remover_ = std::make_unique<seg::AngleGroundRemover>(params);
  }

  void close(StageContext& ctx) override {
    if (impossible_ > 0) ctx.log().warn("{} points with impossible rings were left out in all", impossible_);
  }

  void process(FrameContext& f) override {
    const PointCloud& in = f.in<PointCloud>("cloud");
    if (!in.has_ring && !in.points.empty())
      throw std::runtime_error(
          "filters.ground_angle needs each point's ring (laser index) to build its range image, and this cloud has "
          "none (PointCloud::has_ring is false): use a source that provides rings, or filters.ground_gpf");
    auto& out = f.emplace<PointCloud>("cloud");
    out.header = in.header;
    out.has_ring = in.has_ring;
    out.has_time = in.has_time;
    if (in.points.empty()) return;
    remover_->classify(std::span<const Point>(in.points), seg::resolve_columns(columns_, in.header.sensor));
    if (const std::size_t bad = remover_->image().impossible_rings(); bad > 0) {
      // Left out of the range image, so never called ground: they pass on, counted.
      if (impossible_ == 0)
        f.stage().log().warn("frame {}: {} point{} with a ring this scan cannot have (up to {}) left out of the range "
                             "image (a corrupt ring value; logged once, the total at the end)",
                             f.index(), bad, bad == 1 ? "" : "s", remover_->image().largest_impossible_ring());
      impossible_ += bad;
    }
    const std::vector<std::uint8_t>& ground = remover_->ground();
    const std::size_t kept = in.points.size() - remover_->ground_count();
    out.points.reserve(kept);
    out.source_index.reserve(kept);
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (!ground[i]) {
        out.points.push_back(in.points[i]);
        out.source_index.push_back(in.original_index(i));
      }
  }

 private:
  int columns_ = 0;
  std::uint64_t impossible_ = 0;
  std::unique_ptr<seg::AngleGroundRemover> remover_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(filters_ground_angle, "Range-image ground removal (Bogoslavskyi & Stachniss)") {
  registrar.add<pnlidar::plugins::GroundAngleStage>("filters.ground_angle");
}
