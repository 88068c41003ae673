// eval.truth_stats: point counts on people by range, from a source's ground truth.

#include <cmath>

#include "pnlidar/plugin.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "core/truth_stats.h"

namespace pnlidar::plugins {

class TruthStatsStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Points per person by range band (0-10, 10-20, >20 m) from ground truth").category(Category::Evaluator);
    c.input<PointCloud>("cloud");
    c.input<GroundTruth>("truth");
    c.param("class", "pedestrian").doc("object class to count");
  }
  void open(StageContext&, const Params& p) override { cls_ = p.get<std::string>("class"); }
  void process(FrameContext& f) override {
    stats_.add_frame(f.in<PointCloud>("cloud").points.size());
    for (const auto& o : f.in<GroundTruth>("truth").objects)
      if (o.cls == cls_) stats_.add_person(std::hypot(o.centroid[0], o.centroid[1]), o.point_count);
  }
  nlohmann::json metrics() const override {
    static const char* names[] = {"0-10", "10-20", "20+"};
    nlohmann::json bands = nlohmann::json::object();
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& b = stats_.band(i);
      bands[names[i]] = {{"observations", b.observations},
                         {"mean_points", b.mean_points()},
                         {"min_points", b.observations ? b.points_min : 0},
                         {"max_points", b.points_max}};
    }
    return {{"kind", "truth_stats"},
            {"class", cls_},
            {"frames", stats_.frames()},
            {"points_per_frame", stats_.mean_points_per_frame()},
            {"seen_per_frame", stats_.mean_people_per_frame()},
            {"bands", bands}};
  }

 private:
  std::string cls_;
  eval::TruthStats stats_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_truth_stats, "Ground-truth statistics: points per person by range") {
  registrar.add<pnlidar::plugins::TruthStatsStage>("eval.truth_stats");
}
