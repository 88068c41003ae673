// eval.classification: a human classifier's detections against labelled boxes (paper
// Sec. 7.3.1): counts at its threshold, PR curve and AP, by range band; PR curve files.

#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "pnlidar/scoring/classification_score.h"
#include "pnlidar/executor.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pr_plot.h"
#include "scoring_adapter.h"
#include "pnlidar/scoring/truth_rules.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

namespace {

using scoring_adapter::axis_box;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Undefined ratios (nothing to divide by) are null in metrics.json, never 0.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json counts_json(const eval::DecisionCounts& c, double ap) {
  return {{"humans", c.humans},
          {"tp", c.tp},
          {"fp", c.fp},
          {"fn", c.fn()},
          {"fn_unclustered", c.fn_unclustered},
          {"precision", number(c.precision())},
          {"recall", number(c.recall())},
          {"f1", number(c.f1())},
          {"ap", number(ap)}};
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  for (const auto& x : list)
    if (x == s) return true;
  return false;
}

}  // namespace

class ClassificationEvaluator : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Human classification against labelled boxes: P/R/F1 at the threshold, PR curve and AP by range "
          "(paper Sec. 7.3.1)")
        .category(Category::Evaluator);
    c.input<Detections>("detections", "the classifier's verdicts, with the clusters' boxes");
    c.input<GroundTruth>("truth", "labelled objects of the same scan");
    c.param<std::vector<std::string>>("classes", {"pedestrian"}).doc("truth classes that are humans");
    c.param<std::vector<std::string>>("ignore_classes", {"group"})
        .doc("truth classes a candidate may overlap without counting (VOC 'difficult')");
    c.param<double>("min_iou", 0.5).at_least(0).below(1).doc("a match needs 3-D box IoU strictly above this");
    c.param<std::int64_t>("min_points", 5).at_least(0).doc("truth humans with fewer points are ignored, not missed");
    c.param<std::int64_t>("max_visibility", 1).range(0, 2)
        .doc("truth humans with a higher visibility code (2 = not seen) are ignored");
    c.param<std::vector<double>>("range", {0.0, 0.0}).length(2, 2).at_least(0).unit("m")
        .doc("[min, max] horizontal range of the truth humans scored, others ignored; max 0 = no limit");
    c.param("unclustered", "missed").choices({"missed", "ignored"})
        .doc("a truth human no cluster overlaps above min_iou: a false negative (missed), or not scored (ignored: "
             "the test set is the labelled clusters, as in the paper)");
    c.param<std::vector<double>>("band_edges", {10.0, 20.0}).above(0).unit("m")
        .doc("increasing range band edges; [10, 20] gives bands 0-10, 10-20, 20+");
    declare_sequence_range(c, "sequence_range")
        .doc("[first, last] header.sequence of the frames scored; last -1 = no end");
    c.param<bool>("require_model", true).doc("skip (and count) frames whose detections were made without a model");
    c.param<bool>("plot", true).doc("with an output folder, draw <name>_pr.png at close");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    const auto range = p.get<std::vector<double>>("range");
    if (range[1] != 0 && range[1] <= range[0])
      issues.push_back({"range", fmt::format("max {} must be above min {} (or 0 for no limit)", range[1], range[0])});
    const auto edges = p.get<std::vector<double>>("band_edges");
    for (std::size_t i = 1; i < edges.size(); ++i)
      if (edges[i] <= edges[i - 1])
        issues.push_back({"band_edges", fmt::format("edges must increase: {} follows {}", edges[i], edges[i - 1])});
    check_sequence_range(p, "sequence_range", issues);
    const auto classes = p.get<std::vector<std::string>>("classes");
    if (classes.empty()) issues.push_back({"classes", "at least one truth class must count as human"});
    for (const auto& c : p.get<std::vector<std::string>>("ignore_classes"))
      if (contains(classes, c)) issues.push_back({"ignore_classes", "'" + c + "' is also in classes"});
  }

  void open(StageContext& ctx, const Params& p) override {
    name_ = ctx.name();
    output_dir_ = ctx.output_dir();
    const auto range = p.get<std::vector<double>>("range");
    truth_rules_ = {p.get<std::vector<std::string>>("classes"), p.get<std::vector<std::string>>("ignore_classes"),
                    std::uint32_t(p.get<std::int64_t>("min_points")), int(p.get<std::int64_t>("max_visibility")),
                    range[0], range[1]};
    scored_ = *sequence_range_of(p, "sequence_range");
    require_model_ = p.get<bool>("require_model");
    plot_ = p.get<bool>("plot");
    score_ = eval::ClassificationScore({p.get<double>("min_iou"), p.get<std::vector<double>>("band_edges"),
                                        p.get<std::string>("unclustered") == "missed"});
  }

  void process(FrameContext& f) override {
    const auto& det = f.in<Detections>("detections");
    const auto& truth = f.in<GroundTruth>("truth");
    const std::uint64_t seq = det.header.sequence;
    if (truth.header.sequence != seq)
      throw std::runtime_error(fmt::format("detections of scan {} arrived with the truth of scan {}: wire both "
                                           "from the same source", seq, truth.header.sequence));
    if (!scored_.contains(seq)) {
      ++frames_outside_sequence_range_;
      return;
    }
    if (!det.has_model()) {
      ++frames_without_model_;
      if (require_model_) return;
    }
    check_shape(det);
    note_threshold(f, det.threshold, seq);

    candidates_.clear();
    for (std::size_t k = 0; k < det.size(); ++k) {
      const auto& centroid = det.clusters->centroids[k];
      candidates_.push_back({axis_box(det.clusters->boxes[k]), std::hypot(centroid[0], centroid[1]),
                             det.probability[k], det.human[k] != 0});
    }
    truths_.clear();
    for (const ObjectTruth& o : truth.objects)
      if (auto t = eval::truth_box({o.cls, axis_box(o.box), o.centroid, o.visibility, o.point_count}, truth_rules_))
        truths_.push_back(*t);
    score_.add_frame(candidates_, truths_);
  }

  void close(StageContext& ctx) override {
    if (output_dir_.empty()) return;
    const eval::PrCurve curve = score_.curve();
    write_file_atomically(output_dir_ / (name_ + "_pr.csv"), eval::pr_csv(curve));
    if (!plot_) return;
    const eval::DecisionCounts& c = score_.counts();
    eval::PrPlotInput plot{name_, curve.points, curve.ap, c.f1(), c.recall(), c.precision(),
                           threshold_seen_ && !threshold_varies_ ? threshold_ : kNaN};
    const std::vector<unsigned char> png = eval::render_pr_plot_png(plot);
    write_file_atomically(output_dir_ / (name_ + "_pr.png"), std::string(png.begin(), png.end()));
    ctx.log().debug("PR curve of {} points written to {}", curve.points.size(), output_dir_.string());
  }

  void reset() override {
    score_.reset();
    frames_without_model_ = frames_outside_sequence_range_ = 0;
    threshold_seen_ = threshold_varies_ = false;
  }

  nlohmann::json metrics() const override {
    const eval::DecisionCounts& c = score_.counts();
    nlohmann::json j = counts_json(c, score_.curve().ap);
    j["kind"] = "classification";
    j["frames"] = score_.frames();
    j["frames_without_model"] = frames_without_model_;
    j["frames_outside_sequence_range"] = frames_outside_sequence_range_;
    j["threshold"] = threshold_seen_ && !threshold_varies_ ? number(threshold_) : nlohmann::json(nullptr);
    j["candidates"] = score_.candidates();
    j["unscored_candidates"] = score_.unscored();
    j["ignored_candidates"] = score_.ignored_candidates();
    j["ignored_objects"] = score_.ignored_truths();
    j["bands"] = nlohmann::json::object();
    for (std::size_t b = 0; b < score_.band_count(); ++b)
      j["bands"][score_.band_name(b)] = counts_json(score_.band_counts(b), score_.band_curve(b).ap);
    return j;
  }

 private:
  static void check_shape(const Detections& det) {
    if (!scoring_adapter::check_verdicts(det)) return;
    const std::size_t n = det.size();
    if (det.clusters->size() != n || det.clusters->boxes.size() != n || det.clusters->centroids.size() != n)
      throw std::runtime_error(fmt::format("detections of scan {}: {} verdicts for {} clusters ({} boxes, {} "
                                           "centroids)", det.header.sequence, n, det.clusters->size(),
                                           det.clusters->boxes.size(), det.clusters->centroids.size()));
  }

  void note_threshold(FrameContext& f, float threshold, std::uint64_t seq) {
    if (!threshold_seen_) {
      threshold_seen_ = true, threshold_ = threshold;
    } else if (threshold != threshold_ && !threshold_varies_) {
      threshold_varies_ = true;
      f.stage().log().warn("the classifier's threshold changed from {} to {} at scan {}: metrics report no "
                           "single threshold", threshold_, threshold, seq);
    }
  }

  std::string name_;
  std::filesystem::path output_dir_;
  eval::TruthRules truth_rules_;
  SequenceRange scored_;
  bool require_model_ = true, plot_ = true;
  eval::ClassificationScore score_;
  std::uint64_t frames_without_model_ = 0, frames_outside_sequence_range_ = 0;
  float threshold_ = 0.5f;
  bool threshold_seen_ = false, threshold_varies_ = false;
  // Reused between frames.
  std::vector<eval::Candidate> candidates_;
  std::vector<eval::TruthBox> truths_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_classification, "Human classification scored against labelled boxes (paper Sec. 7.3.1)") {
  registrar.add<pnlidar::plugins::ClassificationEvaluator>("eval.classification");
}
