// localization.scan_match: corrects the scan's odometry pose by matching it against a map of
// the static structure built from the earlier scans, so that stages which place
// clusters in the world (trackers, experts, maps) work in a frame that does not drift.

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/scan_matcher.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

namespace loc = pnlidar::localization;

class ScanMatchStage : public Stage {
 public:
  static void declare(Contract& c) {
    const loc::MatchRules d;
    c.doc("Scan-to-map matching: replaces the scan's odometry pose by one registered against a map of the earlier "
          "scans (x, y, heading; point-to-line Gauss-Newton against the map's nearest points)")
        .category(Category::Filter);
    c.input<PointCloud>("cloud", "a scan (or a cloud derived from one) in the sensor frame; header.sensor_pose is "
                                 "the odometry (identity without one)");
    c.output<PointCloud>("cloud", "the same points with header.sensor_pose corrected (x, y, yaw; z, roll, pitch "
                                  "as they came) and has_pose set");
    c.param<double>("min_z", d.min_z).unit("m")
        .doc("lowest point used, sensor frame; the default keeps the structure above people's heads for a sensor "
             "about 0.8 m up");
    c.param<double>("max_z", d.max_z).unit("m").doc("highest point used, sensor frame");
    c.param<double>("min_range", d.min_range).at_least(0).unit("m").doc("nearer points (the robot) are not used");
    c.param<double>("max_range", d.max_range).above(0).unit("m").doc("farther points are not used");
    c.param<double>("cell", d.cell).above(0).unit("m").doc("the map's grid on the floor; the scan keeps one point per cell");
    c.param<double>("max_correspondence", d.max_correspondence).above(0).unit("m")
        .doc("a scan point farther than this from its nearest map point does not pull the match");
    c.param<double>("inlier_distance", d.inlier_distance).above(0).unit("m")
        .doc("a scan point this near the map after the match fits it");
    c.param<std::int64_t>("max_iterations", d.max_iterations).range(1, 1000).doc("ICP iterations at most");
    c.param<double>("min_inlier_share", d.min_inlier_share).range(0, 1)
        .doc("a match is kept only if this share of the scan's points lie within max_correspondence of the map");
    c.param<std::int64_t>("min_points", std::int64_t(d.min_points)).range(3, 10000000)
        .doc("a scan with fewer usable points is not matched: the prediction from odometry stands");
    c.param<double>("max_correction", d.max_correction).above(0).unit("m")
        .doc("a match farther than this from the odometry's prediction is refused (a wrong local minimum)");
    c.param<double>("max_turn_correction", d.max_turn_correction).above(0).unit("rad")
        .doc("likewise for the heading");
    c.param<double>("keyframe_distance", d.keyframe_distance).at_least(0).unit("m")
        .doc("a scan joins the map once the robot has moved this far since the last one that did");
    c.param<double>("keyframe_turn", d.keyframe_turn).at_least(0).unit("rad").doc("or turned this much");
    c.param<std::int64_t>("max_map_points", std::int64_t(d.max_map_points)).range(1000, 100000000)
        .doc("the map stops growing at this many occupied cells");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (auto problem = rules_from(p).problem()) issues.push_back(ParamIssue::from_named_problem(*problem));
  }

  void open(StageContext&, const Params& p) override { matcher_.emplace(rules_from(p)); }

  void process(FrameContext& f) override {
    const PointCloud& in = f.in<PointCloud>("cloud");
    const Pose3& odometry = in.header.sensor_pose;
    const loc::Pose2 odometry2 = in.header.has_pose ? loc::Pose2{odometry.x, odometry.y, odometry.yaw} : loc::Pose2{};
    if (!std::isfinite(odometry2.x) || !std::isfinite(odometry2.y) || !std::isfinite(odometry2.yaw))
      throw std::runtime_error(fmt::format("frame {}: the odometry pose is not finite", in.header.sequence));
    const loc::PointsView view{in.points.empty() ? nullptr : &in.points[0].x, in.points.size(), sizeof(Point)};
    const loc::MatchResult r = matcher_->correct(view, odometry2);
    auto& out = f.emplace<PointCloud>("cloud");
    out = in;
    out.header.has_pose = true;
    out.header.sensor_pose.x = r.pose.x;
    out.header.sensor_pose.y = r.pose.y;
    out.header.sensor_pose.yaw = r.pose.yaw;
    inliers_sum_ += r.inlier_share;
    points_sum_ += double(r.points_used);
  }

  void reset() override {
    if (matcher_) matcher_->reset();
    inliers_sum_ = points_sum_ = 0;
  }

  nlohmann::json metrics() const override {
    if (!matcher_) return nlohmann::json::object();
    const loc::MatchCounters& c = matcher_->counters();
    const double scans = c.scans ? double(c.scans) : 1.0;
    return {{"kind", "scan_match"},
            {"scans", c.scans},
            {"matched", c.matched},
            {"too_few_points", c.too_few},
            {"no_fit", c.no_fit},
            {"too_far", c.too_far},
            {"keyframes", c.keyframes},
            {"distance_fields", c.fields},
            {"map_points", matcher_->map_points()},
            {"mean_points_used", points_sum_ / scans},
            {"mean_inlier_share", inliers_sum_ / scans},
            {"mean_correction_m", c.matched ? c.correction_sum / double(c.matched) : 0.0},
            {"max_correction_m", c.correction_max}};
  }

 private:
  static loc::MatchRules rules_from(const Params& p) {
    loc::MatchRules r;
    r.min_z = p.get<double>("min_z");
    r.max_z = p.get<double>("max_z");
    r.min_range = p.get<double>("min_range");
    r.max_range = p.get<double>("max_range");
    r.cell = p.get<double>("cell");
    r.inlier_distance = p.get<double>("inlier_distance");
    r.max_correspondence = p.get<double>("max_correspondence");
    r.max_iterations = int(p.get<std::int64_t>("max_iterations"));
    r.min_inlier_share = p.get<double>("min_inlier_share");
    r.min_points = std::size_t(p.get<std::int64_t>("min_points"));
    r.max_correction = p.get<double>("max_correction");
    r.max_turn_correction = p.get<double>("max_turn_correction");
    r.keyframe_distance = p.get<double>("keyframe_distance");
    r.keyframe_turn = p.get<double>("keyframe_turn");
    r.max_map_points = std::size_t(p.get<std::int64_t>("max_map_points"));
    return r;
  }

  std::optional<loc::ScanMatcher> matcher_;
  double inliers_sum_ = 0, points_sum_ = 0;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(localization_scan_match, "Scan-to-map matching that corrects odometry drift (x, y, heading)") {
  registrar.add<pnlidar::plugins::ScanMatchStage>("localization.scan_match");
}
