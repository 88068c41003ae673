// experts.truth: labels clusters from ground truth (the annotator of the paper's offline baseline,
// and the source of the online learner's initial samples) and picks which become training samples.

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "core/sample_picker.h"
#include "core/truth_labels.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/features.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

namespace {

experts::AxisBox axis_box(const Box3& b) { return {b.min, b.max}; }

}  // namespace

class TruthExpert : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Labels clusters from ground truth (3-D IoU with labelled boxes) and samples them as training data")
        .category(Category::Expert);
    c.input<FeatureMatrix>("features", "feature rows of the clusters to label; its cluster list has their boxes");
    c.input<GroundTruth>("truth", "the labelled objects of the same frame");
    c.output<SampleBatch>("samples", "the chosen rows, labelled +1 (target) or -1 (background), expert \"truth\"");
    c.param<std::vector<std::string>>("classes", {"pedestrian"})
        .doc("ground-truth classes whose objects make positives");
    c.param<double>("min_iou", 0.5)
        .at_least(0)
        .below(1)
        .doc("a positive's box overlaps a target object's box by more than this (3-D IoU)");
    c.param<double>("negative_max_iou", 0.1)
        .at_least(0)
        .below(1)
        .doc("a negative's box overlaps every labelled object's box (any class, any visibility) by at most this");
    c.param<std::int64_t>("positives", 0).at_least(0).doc("positive samples to take in total (0: no limit)");
    c.param<std::int64_t>("negatives", 0).at_least(0).doc("negative samples to take in total (0: no limit)");
    c.param("mode", "stream")
        .choices({"stream", "uniform"})
        .doc(
            "stream: each frame, the positives and as many random negatives; uniform: exactly positives and "
            "negatives drawn uniformly over sequence_range, emitted once at its end");
    c.param<double>("keep_probability", 1.0)
        .above(0)
        .at_most(1)
        .doc("stream mode: chance that an eligible positive is taken");
    declare_sequence_range(c, "sequence_range")
        .doc("[first, last] header.sequence of the frames labelled, inclusive; last -1: no end");
    c.param<std::int64_t>("min_points", 3).at_least(1).doc("clusters with fewer points are never labelled");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    if (p.get<double>("negative_max_iou") > p.get<double>("min_iou"))
      issues.push_back({"negative_max_iou", "must not exceed min_iou"});
    check_sequence_range(p, "sequence_range", issues);
    if (p.get<std::string>("mode") == "uniform")
      for (const char* name : {"positives", "negatives"})
        if (p.get<std::int64_t>(name) == 0)
          issues.push_back({name, "uniform mode draws a fixed number: give positives and negatives above 0"});
  }

  void open(StageContext& ctx, const Params& p) override {
    classes_ = p.get<std::vector<std::string>>("classes");
    rules_ = {p.get<double>("min_iou"), p.get<double>("negative_max_iou"),
              std::uint32_t(p.get<std::int64_t>("min_points"))};
    uniform_ = p.get<std::string>("mode") == "uniform";
    positives_ = std::uint64_t(p.get<std::int64_t>("positives"));
    negatives_ = std::uint64_t(p.get<std::int64_t>("negatives"));
    range_ = *sequence_range_of(p, "sequence_range");
    seed_ = ctx.seed();
    stream_ = experts::StreamPicker({positives_, negatives_, p.get<double>("keep_probability")}, seed_);

    // Without an announcement the first frame fixes the feature set.
    if (const auto features = ctx.input_features("features")) {
      signature_ = features->signature;
      dimension_ = features->dimension;
      signature_from_ = "the features input's announcement";
      ctx.describe_features("samples", *features);
    }
    if (uniform_) plan_emission(ctx);
    reset();
  }

  void process(FrameContext& f) override {
    ++processed_;
    const auto& features = f.in<FeatureMatrix>("features");
    const auto& truth = f.in<GroundTruth>("truth");
    const std::uint64_t seq = features.header.sequence;
    check(features, truth);
    if (uniform_ && emitted_) return;
    if (range_.contains(seq)) {
      label(features, truth);
      ++frames_;
      if (uniform_)
        offer(features);
      else
        take_stream(f, features);
    }
    if (uniform_ && seq >= emit_at_) emit_uniform(f, features.header);
  }

  void close(StageContext& ctx) override {
    // A run that never got to a frame (another stage failed to open) has nothing to say here.
    if (uniform_ && !emitted_ && processed_ > 0)
      ctx.log().warn("the uniform sample was never emitted: no frame reached sequence {} (labelled {} frames)",
                     emit_at_, frames_);
  }

  void reset() override {
    stream_.reset();
    rng_ = experts::SplitMix64(seed_);
    positive_pool_.clear();
    negative_pool_.clear();
    emitted_ = false;
    frames_ = eligible_positives_ = eligible_negatives_ = emitted_positives_ = emitted_negatives_ = batches_ = 0;
    emitted_at_.reset();
  }

  nlohmann::json metrics() const override {
    return {{"kind", "samples"},
            {"mode", uniform_ ? "uniform" : "stream"},
            {"frames", frames_},
            {"positives", emitted_positives_},
            {"negatives", emitted_negatives_},
            {"batches", batches_},
            {"eligible_positives", eligible_positives_},
            {"eligible_negatives", eligible_negatives_},
            {"emitted_at", emitted_at_ ? nlohmann::json(*emitted_at_) : nlohmann::json()}};
  }

 private:
  // Uniform mode emits at the last frame of the range the source will produce, so the batch (and
  // the model trained on it) is ready for the frames after the range, even when the source's
  // segment ends with the range and the next frame is far past it.
  void plan_emission(StageContext& ctx) {
    const nlohmann::json& about = ctx.input_description("truth");
    std::optional<FramePlan> plan;
    try {
      plan = FramePlan::announced_in(about);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("the truth input's announced segments are unusable: {}", e.what()));
    }
    if (plan) {
      const std::optional<std::uint64_t> last = plan->last_in(range_);
      if (!last)
        throw ParamError("sequence_range", fmt::format("none of the frames the source announced ({}) is in the range",
                                                       about["segments"].dump()));
      emit_at_ = *last;
      return;
    }
    if (!range_.last)
      throw ParamError("sequence_range",
                       "uniform mode must know where the range ends: give its last sequence, or use a source that "
                       "announces its frames (sources.simulator)");
    emit_at_ = *range_.last;
  }

  void check(const FeatureMatrix& features, const GroundTruth& truth) {
    const std::uint64_t seq = features.header.sequence;
    if (truth.header.sequence != seq)
      throw std::runtime_error(
          fmt::format("the features are of frame {} but the truth is of frame {}", seq, truth.header.sequence));
    if (!features.clusters)
      throw std::runtime_error(fmt::format("frame {}: the feature matrix has no cluster list (boxes are needed)", seq));
    const ClusterList& clusters = *features.clusters;
    if (features.rows() != clusters.size() || features.values.size() != features.rows() * features.dimension ||
        clusters.boxes.size() != clusters.size())
      throw std::runtime_error(
          fmt::format("frame {}: {} feature values of dimension {} do not match {} clusters with "
                      "{} boxes",
                      seq, features.values.size(), features.dimension, clusters.size(), clusters.boxes.size()));
    if (!signature_) {
      signature_ = features.signature, dimension_ = features.dimension;
      signature_from_ = fmt::format("frame {}", seq);
    } else if (features.signature != *signature_ || features.dimension != dimension_) {
      throw std::runtime_error(
          fmt::format("frame {}: features '{}' (dimension {}) differ from '{}' (dimension {}) of {}", seq,
                      features.signature, features.dimension, *signature_, dimension_, signature_from_));
    }
  }

  void label(const FeatureMatrix& features, const GroundTruth& truth) {
    objects_.clear();
    for (const ObjectTruth& o : truth.objects) {
      const bool target = o.visibility <= 1 && std::find(classes_.begin(), classes_.end(), o.cls) != classes_.end();
      objects_.push_back({axis_box(o.box), target});
    }
    const ClusterList& clusters = *features.clusters;
    positive_ids_.clear();
    negative_ids_.clear();
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      const auto verdict = experts::label_cluster(axis_box(clusters.boxes[k]),
                                                  std::uint32_t(clusters.points_of(k).size()), objects_, rules_);
      if (verdict == experts::Verdict::kPositive) positive_ids_.push_back(std::uint32_t(k));
      if (verdict == experts::Verdict::kNegative) negative_ids_.push_back(std::uint32_t(k));
    }
    eligible_positives_ += positive_ids_.size();
    eligible_negatives_ += negative_ids_.size();
  }

  void take_stream(FrameContext& f, const FeatureMatrix& features) {
    stream_.pick(positive_ids_, negative_ids_, take_positives_, take_negatives_);
    if (take_positives_.empty() && take_negatives_.empty()) return;
    SampleBatch& batch = start_batch(f, features.header);
    for (std::uint32_t k : take_positives_)
      add(batch, features.row(k), +1, {features.header.sequence, std::int32_t(k)});
    for (std::uint32_t k : take_negatives_)
      add(batch, features.row(k), -1, {features.header.sequence, std::int32_t(k)});
    finish(batch);
  }

  void offer(const FeatureMatrix& features) {
    if (positive_pool_.dimension() != dimension_ || positive_pool_.capacity() != positives_) {
      positive_pool_ = experts::RowReservoir(positives_, dimension_);
      negative_pool_ = experts::RowReservoir(negatives_, dimension_);
    }
    for (std::uint32_t k : positive_ids_)
      positive_pool_.offer(features.row(k), {features.header.sequence, std::int32_t(k)}, rng_);
    for (std::uint32_t k : negative_ids_)
      negative_pool_.offer(features.row(k), {features.header.sequence, std::int32_t(k)}, rng_);
  }

  void emit_uniform(FrameContext& f, const FrameHeader& header) {
    emitted_ = true;
    emitted_at_ = header.sequence;
    if (positive_pool_.size() < positives_ || negative_pool_.size() < negatives_)
      f.stage().log().warn(
          "the range held only {} eligible positives and {} negatives: emitting {} and {} of the {} "
          "and {} asked for",
          positive_pool_.offered(), negative_pool_.offered(), positive_pool_.size(), negative_pool_.size(), positives_,
          negatives_);
    SampleBatch& batch = start_batch(f, header);
    // In frame order, so the batch reads as the range did.
    for (const auto* pool : {&positive_pool_, &negative_pool_}) {
      order_.resize(pool->size());
      std::iota(order_.begin(), order_.end(), std::size_t(0));
      std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
        const auto &x = pool->tag(a), &y = pool->tag(b);
        return x.sequence != y.sequence ? x.sequence < y.sequence : x.cluster < y.cluster;
      });
      for (std::size_t k : order_) add(batch, pool->row(k), pool == &positive_pool_ ? +1 : -1, pool->tag(k));
    }
    finish(batch);
  }

  SampleBatch& start_batch(FrameContext& f, const FrameHeader& header) {
    SampleBatch& batch = f.emplace<SampleBatch>("samples");
    batch.header = header;
    batch.signature = *signature_;
    batch.dimension = dimension_;
    return batch;
  }

  static void add(SampleBatch& batch, std::span<const float> row, std::int8_t label, const experts::RowTag& tag) {
    batch.values.insert(batch.values.end(), row.begin(), row.end());
    batch.labels.push_back(label);
    batch.origins.push_back({tag.sequence, tag.cluster, -1, "truth"});
  }

  void finish(const SampleBatch& batch) {
    emitted_positives_ += batch.positives();
    emitted_negatives_ += batch.negatives();
    ++batches_;
  }

  // Parameters.
  std::vector<std::string> classes_;
  experts::LabelRules rules_;
  bool uniform_ = false;
  std::uint64_t positives_ = 0, negatives_ = 0;
  SequenceRange range_;
  std::uint64_t seed_ = 0;
  std::uint64_t emit_at_ = 0;  // uniform: the sequence at (or past) which the sample is emitted
  // What every frame's features must be.
  std::optional<std::string> signature_;
  std::uint32_t dimension_ = 0;
  std::string signature_from_;
  // State.
  experts::StreamPicker stream_{{}, 0};
  experts::SplitMix64 rng_;
  experts::RowReservoir positive_pool_, negative_pool_;
  bool emitted_ = false;
  std::optional<std::uint64_t> emitted_at_;
  std::uint64_t frames_ = 0, eligible_positives_ = 0, eligible_negatives_ = 0;
  std::uint64_t processed_ = 0;  // process() calls, labelled or not
  std::uint64_t emitted_positives_ = 0, emitted_negatives_ = 0, batches_ = 0;
  // Reused between frames.
  std::vector<experts::TruthObject> objects_;
  std::vector<std::uint32_t> positive_ids_, negative_ids_, take_positives_, take_negatives_;
  std::vector<std::size_t> order_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(experts_truth, "Training samples labelled from ground truth (IoU with labelled boxes)") {
  registrar.add<pnlidar::plugins::TruthExpert>("experts.truth");
}
