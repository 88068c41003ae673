// eval.localization: how far the scans' poses are from the true poses of the ground truth.

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/pose_errors.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

class LocalizationEvalStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Pose error of the scans (odometry, or a scan matcher's correction) against the truth's sensor pose")
        .category(Category::Evaluator);
    c.input<PointCloud>("cloud", "a scan whose header.sensor_pose is the estimate");
    c.input<GroundTruth>("truth", "the same scan's truth; header.sensor_pose is the true pose, in the same world frame");
  }

  void process(FrameContext& f) override {
    const FrameHeader& estimate = f.in<PointCloud>("cloud").header;
    const FrameHeader& truth = f.in<GroundTruth>("truth").header;
    if (!estimate.has_pose || !truth.has_pose)
      throw std::runtime_error(fmt::format("frame {}: {} has no pose", estimate.sequence,
                                           estimate.has_pose ? "the truth" : "the cloud"));
    const Pose3& e = estimate.sensor_pose;
    const Pose3& t = truth.sensor_pose;
    if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.yaw))
      throw std::runtime_error(fmt::format("frame {}: the cloud's pose is not finite", estimate.sequence));
    errors_.add(e.x, e.y, e.yaw, t.x, t.y, t.yaw);
  }

  void reset() override { errors_ = {}; }

  nlohmann::json metrics() const override {
    const eval::PoseErrorSummary s = errors_.summary();
    return {{"kind", "localization"},     {"frames", s.frames},      {"mean_m", s.mean_m},
            {"rmse_m", s.rmse_m},         {"median_m", s.median_m},  {"p95_m", s.p95_m},
            {"max_m", s.max_m},           {"last_m", s.last_m},      {"mean_yaw_rad", s.mean_yaw_rad},
            {"max_yaw_rad", s.max_yaw_rad}};
  }

 private:
  eval::PoseErrors errors_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_localization, "Pose error against the ground truth's sensor pose") {
  registrar.add<pnlidar::plugins::LocalizationEvalStage>("eval.localization");
}
