// eval.segmentation: how each labelled person came out of the clusterer (correct, missed,
// over- or under-segmented), by range band.

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include <fmt/format.h>

#include "pnlidar/plugin.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/ground_truth.h"
#include "core/segmentation_score.h"

namespace pnlidar::plugins {

namespace {

nlohmann::json counts_json(const eval::SegmentationCounts& c) {
  return {{"humans", c.humans},         {"correct", c.correct}, {"missed", c.missed},
          {"over_segmented", c.over},   {"under_segmented", c.under}, {"precision", c.precision()}};
}

bool inside(const Box3& b, const Point& p) {
  return p.x >= b.min[0] && p.x <= b.max[0] && p.y >= b.min[1] && p.y <= b.max[1] && p.z >= b.min[2] &&
         p.z <= b.max[2];
}

}  // namespace

class SegmentationEvaluator : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Segmentation precision per person: correct, missed, over-/under-segmented (paper Sec. 7.1)")
        .category(Category::Evaluator);
    c.input<ClusterList>("clusters");
    c.input<GroundTruth>("truth");
    c.input<PointCloud>("scan", "the original scan; needed only when the truth has no per-point ids").optional_port();
    c.param<std::vector<std::string>>("classes", {"pedestrian"}).doc("ground-truth classes that count as people");
    c.param<std::int64_t>("min_points", 1).at_least(1).doc("people with fewer labelled points are not scored");
    c.param<double>("over_fraction", 0.2).above(0).at_most(0.5).doc("share of a person a cluster must hold to count as a part");
    c.param<double>("under_ratio", 1.3).above(1).doc("the majority cluster may hold at most this times the person's points");
  }

  void open(StageContext&, const Params& p) override {
    classes_ = p.get<std::vector<std::string>>("classes");
    min_points_ = std::uint32_t(p.get<std::int64_t>("min_points"));
    score_ = eval::SegmentationScore({p.get<double>("over_fraction"), p.get<double>("under_ratio")});
  }

  void process(FrameContext& f) override {
    const auto& clusters = f.in<ClusterList>("clusters");
    const auto& truth = f.in<GroundTruth>("truth");
    auto scan = f.in_ptr<PointCloud>("scan");
    ++frames_;

    // Per-point ids: from the truth, or from the labelled boxes over the original scan.
    const std::vector<std::int32_t>* ids = &truth.point_instance;
    std::vector<HumanBox> boxes;
    for (std::size_t k = 0; k < truth.objects.size(); ++k) {
      const ObjectTruth& o = truth.objects[k];
      if (o.visibility >= 2 || !is_person(o.cls)) continue;
      boxes.push_back({truth.point_instance.empty() ? std::int32_t(k + 1) : o.id, &o});
    }
    if (truth.point_instance.empty()) {
      if (!scan)
        throw std::runtime_error("the truth has no per-point ids: connect input 'scan' (the original scan) so "
                                 "people's points can be taken from their boxes");
      box_ids_.assign(scan->points.size(), 0);
      for (std::size_t i = 0; i < scan->points.size(); ++i)
        for (const auto& b : boxes)
          if (inside(b.object->box, scan->points[i])) {
            box_ids_[i] = b.id;
            break;
          }
      ids = &box_ids_;
    }

    cluster_of_point_.assign(ids->size(), -1);
    cluster_sizes_.clear();
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      auto members = clusters.points_of(c);
      cluster_sizes_.push_back(std::uint32_t(members.size()));
      for (std::uint32_t i : members) {
        std::uint32_t original = clusters.cloud->original_index(i);
        if (original >= cluster_of_point_.size())
          throw std::runtime_error(fmt::format("cluster {} holds point {} of a scan of {} points: the clusters were "
                                               "not made from the scan this truth labels", c, original,
                                               cluster_of_point_.size()));
        cluster_of_point_[original] = std::int32_t(c);
      }
    }

    counts_.clear();
    for (std::int32_t id : *ids)
      if (id > 0) ++counts_[id];
    humans_.clear();
    for (const auto& b : boxes) {
      std::uint32_t labelled = counts_.count(b.id) ? counts_[b.id] : 0;
      if (labelled < min_points_) continue;
      humans_.push_back({b.id, std::hypot(b.object->centroid[0], b.object->centroid[1]), labelled});
    }
    const auto outcomes = score_.add_frame(*ids, cluster_of_point_, cluster_sizes_, humans_);
    for (std::size_t h = 0; h < outcomes.size(); ++h)
      if (outcomes[h] == eval::HumanOutcome::UnderSegmented)
        count_intruders(clusters, *ids, truth.point_class, humans_[h].id, score_.last_majority_clusters()[h]);
  }

  nlohmann::json metrics() const override {
    nlohmann::json j = counts_json(score_.total());
    j["kind"] = "segmentation";
    j["frames"] = frames_;
    static const char* names[] = {"0-10", "10-20", "20+"};
    j["bands"] = nlohmann::json::object();
    for (std::size_t i = 0; i < 3; ++i) j["bands"][names[i]] = counts_json(score_.band(i));
    nlohmann::json with = {{"other_object", under_with_object_}, {"scene", under_with_scene_}};
    for (const auto& [code, n] : under_with_scene_class_) with["scene_by_class"][std::to_string(code)] = n;
    j["under_segmented_with"] = with;
    return j;
  }

 private:
  // What an under-segmented person was merged with: the larger share of the foreign points
  // in its cluster, another labelled object or the unlabelled scene (by point class code,
  // where the truth has one: the source documents its codes).
  void count_intruders(const ClusterList& clusters, const std::vector<std::int32_t>& ids,
                       const std::vector<std::uint8_t>& point_class, std::int32_t person, std::int32_t cluster) {
    if (cluster < 0) return;
    std::uint32_t object = 0, scene = 0;
    class_votes_.assign(256, 0);
    for (std::uint32_t i : clusters.points_of(std::size_t(cluster))) {
      const std::uint32_t original = clusters.cloud->original_index(i);
      const std::int32_t id = ids[original];
      if (id == person) continue;
      if (id > 0) ++object;
      else ++scene, ++class_votes_[original < point_class.size() ? point_class[original] : 0];
    }
    if (object >= scene) {
      ++under_with_object_;
      return;
    }
    ++under_with_scene_;
    if (!point_class.empty())
      ++under_with_scene_class_[int(std::max_element(class_votes_.begin(), class_votes_.end()) - class_votes_.begin())];
  }

  struct HumanBox {
    std::int32_t id;
    const ObjectTruth* object;
  };
  bool is_person(const std::string& cls) const {
    for (const auto& c : classes_)
      if (c == cls) return true;
    return false;
  }

  std::vector<std::string> classes_;
  std::uint32_t min_points_ = 1;
  eval::SegmentationScore score_;
  std::uint64_t frames_ = 0;
  // Reused between frames.
  std::vector<std::int32_t> box_ids_, cluster_of_point_;
  std::vector<std::uint32_t> cluster_sizes_;
  std::unordered_map<std::int32_t, std::uint32_t> counts_;
  std::vector<eval::HumanToScore> humans_;
  std::vector<std::uint32_t> class_votes_;
  std::uint64_t under_with_object_ = 0, under_with_scene_ = 0;
  std::map<int, std::uint64_t> under_with_scene_class_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_segmentation, "Segmentation precision per person (paper Sec. 7.1)") {
  registrar.add<pnlidar::plugins::SegmentationEvaluator>("eval.segmentation");
}
