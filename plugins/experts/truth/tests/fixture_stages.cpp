// Test-only stage: feature rows for clusters cut from a simulated scan by its ground truth, so
// experts.truth can be run behind sources.simulator without the real clusterer and features.
// One cluster per person or trolley (its labelled points), one per kind of static surface.

#include <cmath>
#include <map>

#include "pnlidar/plugin.h"
#include "pnlidar/types/features.h"
#include "pnlidar/types/ground_truth.h"

namespace pnlidar::fixtures {

class TruthClusters : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("test fixture: clusters from per-point ground truth, features [points, range]").category(Category::Features);
    c.input<PointCloud>("cloud");
    c.input<GroundTruth>("truth");
    c.output<FeatureMatrix>("features");
  }
  void open(StageContext& ctx, const Params&) override {
    ctx.describe_features("features", FeatureSetDescription{"fixture/1:points,range", 2, {}});
  }
  void process(FrameContext& f) override {
    auto cloud = f.in_ptr<PointCloud>("cloud");
    const auto& truth = f.in<GroundTruth>("truth");
    std::map<std::int64_t, std::vector<std::uint32_t>> groups;  // object id, or -class for the scene
    for (std::uint32_t i = 0; i < cloud->points.size(); ++i) {
      const int cls = truth.point_class[i];
      if (truth.point_instance[i] > 0)
        groups[truth.point_instance[i]].push_back(i);
      else if (cls >= 3 && cls <= 7)
        groups[-cls].push_back(i);  // walls, pillars, glass, furniture, plants
    }
    auto clusters = std::make_shared<ClusterList>();
    clusters->header = cloud->header;
    clusters->cloud = cloud;
    auto& out = f.emplace<FeatureMatrix>("features");
    out.header = cloud->header;
    out.signature = "fixture/1:points,range";
    out.dimension = 2;
    for (const auto& [id, members] : groups) {
      clusters->add(members);
      const auto& c = clusters->centroids.back();
      out.values.push_back(float(members.size()));
      out.values.push_back(std::hypot(c[0], c[1]));
    }
    out.clusters = clusters;
  }
};

}  // namespace pnlidar::fixtures

PNLIDAR_PLUGIN(experts_truth_fixture, "experts.truth test fixtures") {
  registrar.add<pnlidar::fixtures::TruthClusters>("fixture.truth_clusters");
}
