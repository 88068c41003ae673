// sinks.clusters: each frame's segmentation as files any outside tool can score: a
// per-point cluster id aligned with the original scan, and each cluster's box.

#include <cstring>

#include <fmt/format.h>

#include "pnlidar/executor.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/clusters.h"

namespace pnlidar::plugins {

class ClustersSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Writes per-point cluster ids (aligned with the scan) and cluster boxes per frame").category(Category::Sink);
    c.input<ClusterList>("clusters");
    c.input<PointCloud>("scan", "the original scan, when the clusters were made from a subset of it").optional_port();
    c.param("dir", "clusters").doc("folder under the run's output folder");
  }
  void open(StageContext& ctx, const Params& p) override {
    if (ctx.output_dir().empty()) {
      ctx.log().warn("no --output folder: nothing is written");
      return;
    }
    dir_ = ctx.output_dir() / p.get<std::string>("dir");
    std::filesystem::create_directories(dir_);
  }
  void process(FrameContext& f) override {
    if (dir_.empty()) return;
    const auto& clusters = f.in<ClusterList>("clusters");
    auto scan = f.in_ptr<PointCloud>("scan");
    std::size_t n = scan ? scan->points.size() : clusters.cloud->points.size();
    if (!scan && !clusters.cloud->source_index.empty())
      throw std::runtime_error("the clusters come from a subset of the scan: connect input 'scan' to align ids with it");

    labels_.assign(n, -1);
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      for (std::uint32_t i : clusters.points_of(c)) {
        std::uint32_t original = clusters.cloud->original_index(i);
        if (original >= n) throw std::runtime_error(fmt::format("cluster {} holds point {} of a {}-point scan", c, original, n));
        labels_[original] = std::int32_t(c);
      }
      list.push_back({{"id", c},
                      {"points", clusters.points_of(c).size()},
                      {"box", {{"min", clusters.boxes[c].min}, {"max", clusters.boxes[c].max}}},
                      {"centroid", clusters.centroids[c]}});
    }
    std::string name = fmt::format("{:06d}", clusters.header.sequence);
    std::string bytes(labels_.size() * sizeof(std::int32_t), '\0');
    std::memcpy(bytes.data(), labels_.data(), bytes.size());  // little-endian int32, as on every target
    write_file_atomically(dir_ / (name + ".label"), bytes);
    nlohmann::json meta = {{"sequence", clusters.header.sequence}, {"stamp", clusters.header.stamp},
                           {"points", n}, {"clusters", list}};
    write_file_atomically(dir_ / (name + ".json"), meta.dump() + "\n");
  }

 private:
  std::filesystem::path dir_;
  std::vector<std::int32_t> labels_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_clusters, "Segmentation output files for outside tools") {
  registrar.add<pnlidar::plugins::ClustersSink>("sinks.clusters");
}
