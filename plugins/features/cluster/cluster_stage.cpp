// features.cluster: one row of the features f1..f10 (Yan et al. 2020, Table 1) per cluster.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/features/cluster_features.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/features.h"

namespace pnlidar::plugins {

namespace {

const std::vector<std::string> kAllFeatures = {"f1", "f2", "f3", "f4", "f5", "f6", "f7", "f8", "f9", "f10"};

void check_list(const ClusterList& in) {
  if (in.offsets.empty() || in.offsets.front() != 0 || in.offsets.back() != in.indices.size() ||
      !std::is_sorted(in.offsets.begin(), in.offsets.end()))
    throw std::runtime_error("the cluster list is malformed (its offsets do not delimit its indices)");
  if (in.size() > 0 && !in.cloud) throw std::runtime_error("the cluster list has clusters but no cloud");
}

}  // namespace

class ClusterFeatureStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Cluster features f1..f10 of Yan et al. 2020 (Table 1): one row per cluster")
        .category(Category::Features);
    c.input<ClusterList>("clusters", "clusters of any clusterer, over their cloud");
    c.output<FeatureMatrix>("features", "one row per input cluster, in the input's order; clusters = the input list");
    c.param("set", std::vector<std::string>{"f1", "f2", "f3", "f4", "f8", "f9", "f10"})
        .choices(kAllFeatures)
        .doc("the features of a row, in any order (rows are always in the order f1..f10); the default is the "
             "paper's 71-value set");
    c.param("intensity_range", std::vector<double>{0.0, 255.0})
        .length(2, 2)
        .unit("intensity (0..255)")
        .doc("[min, max] covered by f9's 25-bin histogram; intensities outside count in the end bins");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.has("set"))
      for (auto& problem : features::FeatureSet::problems(p.get<std::vector<std::string>>("set")))
        issues.push_back({"set", std::move(problem)});
    if (p.has("intensity_range")) {
      const auto r = p.get<std::vector<double>>("intensity_range");
      if (r.size() == 2 && !(r[0] < r[1]))
        issues.push_back({"intensity_range", "the minimum must be below the maximum"});
    }
  }

  void open(StageContext& ctx, const Params& p) override {
    set_ = features::FeatureSet::parse(p.get<std::vector<std::string>>("set"));
    const auto range = p.get<std::vector<double>>("intensity_range");
    options_.intensity_min = range.at(0);
    options_.intensity_max = range.at(1);
    signature_ = set_.signature();
    layout_.clear();
    for (const auto& slot : set_.layout()) layout_.push_back({std::string(slot.name), slot.offset, slot.size});
    ctx.describe_features("features", FeatureSetDescription{signature_, set_.dimension(), layout_});
  }

  void process(FrameContext& f) override {
    auto in = f.in_ptr<ClusterList>("clusters");
    if (!in) throw std::runtime_error("no cluster list on input 'clusters'");
    check_list(*in);
    auto& out = f.emplace<FeatureMatrix>("features");
    out.header = in->header;
    out.clusters = in;
    out.signature = signature_;
    out.layout = layout_;
    out.dimension = set_.dimension();
    out.values.resize(in->size() * set_.dimension());
    if (in->size() == 0) return;
    const auto points = features::view_of(std::span<const Point>(in->cloud->points));
    for (std::size_t k = 0; k < in->size(); ++k) {
      const std::span<float> row(out.values.data() + k * set_.dimension(), set_.dimension());
      try {
        features::compute(set_, points, in->points_of(k), row, scratch_, options_);
      } catch (const std::exception& e) {
        throw std::runtime_error("cluster " + std::to_string(k) + " of " + std::to_string(in->size()) + " (scan " +
                                 std::to_string(in->header.sequence) + "): " + e.what());
      }
    }
  }

 private:
  features::FeatureSet set_;
  features::FeatureOptions options_;
  features::FeatureScratch scratch_;
  std::string signature_;
  std::vector<FeatureBlock> layout_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(features_cluster, "Cluster features f1..f10 (Yan et al. 2020, Table 1)") {
  registrar.add<pnlidar::plugins::ClusterFeatureStage>("features.cluster");
}
