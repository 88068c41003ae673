// filters.ground_z: keeps the points within a band of heights (pcl::PassThrough on z).

#include <string>

#include "core/z_pass_through.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar::plugins {

class GroundZStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Ground removal by height: keeps z_min <= z <= z_max in the sensor frame (the authors' PassThrough)")
        .category(Category::Filter);
    c.input<PointCloud>("cloud", "a scan, or a cloud derived from one");
    c.output<PointCloud>("cloud", "the points kept; source_index maps them to the original scan");
    c.param<double>("z_min", -0.8).unit("m").doc("lowest height kept (inclusive); the floor is at minus the sensor height");
    c.param<double>("z_max", 1e9).unit("m")
        .doc("highest height kept (inclusive); 1e9 = no limit. The authors' detector used 1.2, adaptive_clustering 2.0");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.get<double>("z_min") > p.get<double>("z_max")) issues.push_back({"z_min", "z_min must not exceed z_max"});
  }

  void open(StageContext&, const Params& p) override {
    band_ = seg::ZPassThrough(p.get<double>("z_min"), p.get<double>("z_max"));
  }

  void process(FrameContext& f) override {
    const PointCloud& in = f.in<PointCloud>("cloud");
    auto& out = f.emplace<PointCloud>("cloud");
    out.header = in.header;
    out.has_ring = in.has_ring;
    out.has_time = in.has_time;
    // One pass: room for every point (the payload lives one frame), filled in order.
    out.points.reserve(in.points.size());
    out.source_index.reserve(in.points.size());
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (band_.keeps(in.points[i])) {
        out.points.push_back(in.points[i]);
        out.source_index.push_back(in.original_index(i));
      }
  }

 private:
  seg::ZPassThrough band_{-0.8, 1e9};
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(filters_ground_z, "Ground removal by a height band (pcl::PassThrough on z)") {
  registrar.add<pnlidar::plugins::GroundZStage>("filters.ground_z");
}
