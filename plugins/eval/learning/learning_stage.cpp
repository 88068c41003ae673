// eval.learning: the per-round analysis of online learning (paper Sec. 7.2-7.3): the P-N
// experts' precision and recall against the classifier's errors and the eigenvalues of
// eq. (14) (Table 5), and every round's model scored on fixed held-out frames (Fig. 15).

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include "cluster_truth.h"
#include "held_out_set.h"
#include "learning_contract.h"
#include "learning_report.h"
#include "learning_state.h"
#include "pnlidar/executor.h"
#include "pnlidar/plugin.h"
#include "pnlidar/sequence_range.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/samples.h"
#include "scoring_adapter.h"
#include "pnlidar/scoring/truth_rules.h"

namespace pnlidar::plugins {

namespace {

using scoring_adapter::axis_box;

}  // namespace

class LearningEvaluator : public Stage {
 public:
  static void declare(Contract& c) { declare_learning_evaluator(c); }
  static void validate(const Params& p, std::vector<ParamIssue>& issues) { validate_learning_evaluator(p, issues); }

  void open(StageContext& ctx, const Params& p) override {
    name_ = ctx.name();
    output_dir_ = ctx.output_dir();
    min_iou_ = p.get<double>("min_iou");
    history_ = eval::LabelHistory(p.get<std::size_t>("history_frames"));
    check_rows_ = p.get<bool>("check_rows");
    corrections_only_ = p.get<std::string>("recall_counts") == "corrections";
    test_range_ = sequence_range_of(p, "test_sequence_range");
    count_test_frames_ = p.get<bool>("count_test_frames");
    threshold_ = float(p.get<double>("threshold"));
    const auto range = p.get<std::vector<double>>("range");
    truth_rules_ = {p.get<std::vector<std::string>>("classes"), p.get<std::vector<std::string>>("ignore_classes"),
                    std::uint32_t(p.get<std::int64_t>("min_points")), int(p.get<std::int64_t>("max_visibility")),
                    range[0], range[1]};
    held_out_ = eval::HeldOutSet({min_iou_, {}, p.get<std::string>("unclustered") == "missed"});
    model_ = ctx.resource<ClassifierModel>("model");
    training_ = ctx.resource<TrainingSet>("training_set");
    gate_ = ctx.resource<ModelVerdict>("gate");
    earlier_ = ctx.resource<EarlierModels>("earlier_models");
    if (!output_dir_.empty()) {
      state_path_ = output_dir_ / fmt::format("{}_state.json", name_);
      if (ctx.resuming()) restore_state(ctx);
    }
    if (test_range_) plan_test_set(ctx);
    if (p.get<bool>("sample_log") && !output_dir_.empty()) open_sample_log(ctx);
  }

  void process(FrameContext& f) override {
    note_earlier_models();
    note_training_set();
    const auto& det = f.in<Detections>("detections");
    const auto& truth = f.in<GroundTruth>("truth");
    const std::uint64_t seq = det.header.sequence;
    if (truth.header.sequence != seq)
      throw std::runtime_error(fmt::format(
          "detections of scan {} arrived with the truth of scan {}: wire both from the same source", seq,
          truth.header.sequence));
    check_shape(det);
    ++frames_;
    const bool test_frame = in_test_range(seq);
    if (!test_frame && held_out_.frames() > 0) test_complete_ = true;  // the held-out segment comes first
    // A resumed run replays the frames the earlier one counted: they are remembered, not counted again.
    const bool counted_before = replayed_until_ && seq <= *replayed_until_;
    label_clusters(det, truth, !counted_before && (!test_frame || count_test_frames_));
    if (test_frame) store_test_frame(f, det, truth);
    if (!counted_before) {
      check_samples(f, "p_samples", det.model_round);
      check_samples(f, "n_samples", det.model_round);
      until_ = seq;
    }
    note_model();
    note_verdict();
    if (test_complete_) score_pending_models(f.stage());
    if (!state_path_.empty() && ++frames_since_saved_ >= kSaveEvery) save_state();
  }

  void close(StageContext& ctx) override {
    if (!pending_.empty()) {
      if (held_out_.frames() > 0) {
        ctx.log().warn("the held-out set is incomplete ({} frames): {} model(s) scored on it at close",
                       held_out_.frames(), pending_.size());
        score_pending_models(ctx);
      } else {
        ctx.log().warn("no held-out frame arrived: {} model(s) not scored", pending_.size());
      }
    }
    if (sample_log_.is_open()) sample_log_.close();
    if (output_dir_.empty()) return;
    save_state();
    for (const auto& [round, r] : rounds_)
      if (r.test)
        write_file_atomically(output_dir_ / fmt::format("{}_round_{}_pr.csv", name_, round),
                              eval::pr_csv(r.test->score.curve));
  }

  void reset() override {
    history_.clear();
    held_out_.clear();
    rounds_.clear();
    pending_.clear();
    test_complete_ = false;
    frames_ = late_test_frames_ = samples_on_test_frames_ = models_scored_ = 0;
    scoring_ms_total_ = scoring_ms_max_ = 0;
    replayed_until_.reset();
    until_ = 0;
    // Resource values already seen stay seen: only models published after the reset are scored.
  }

  nlohmann::json metrics() const override {
    nlohmann::json rounds = nlohmann::json::array();
    eval::RoundTally overall, all;
    for (const auto& [round, r] : rounds_) {
      rounds.push_back(eval::round_json(round, r, corrections_only_));
      all += r.tally;
      if (round >= 0) overall += r.tally;
    }
    nlohmann::json over = eval::stability_json(overall, corrections_only_);
    over["rounds"] = std::count_if(rounds_.begin(), rounds_.end(), [](const auto& r) { return r.first >= 0; });
    over["frames"] = overall.frames;
    const eval::DecisionCounts& census = held_out_.census();
    return {
        {"kind", "learning"},
        {"recall_counts", corrections_only_ ? "corrections" : "all"},
        {"frames", frames_},
        {"rounds", rounds},
        {"overall", over},
        {"summary", eval::summary_json(rounds_)},
        {"test_set",
         {{"frames", held_out_.frames()},
          {"expected_frames", expected_test_frames_ ? nlohmann::json(*expected_test_frames_) : nlohmann::json(nullptr)},
          {"complete", test_complete_},
          {"humans", census.humans},
          {"fn_unclustered", census.fn_unclustered},
          {"candidates", held_out_.candidates()},
          {"ignored_objects", held_out_.ignored_objects()},
          {"late_frames", late_test_frames_}}},
        {"unverifiable", all.unverifiable()},
        {"unverifiable_reasons",
         {{"forgotten", all.forgotten}, {"no_cluster", all.no_cluster}, {"row_mismatch", all.row_mismatch}}},
        {"samples_on_test_frames", samples_on_test_frames_},
        {"scoring", {{"models", models_scored_}, {"total_ms", scoring_ms_total_}, {"max_ms", scoring_ms_max_}}}};
  }

 private:
  void plan_test_set(StageContext& ctx) {
    std::optional<FramePlan> plan;
    try {
      plan = FramePlan::announced_in(ctx.input_description("truth"));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("the truth input's announced segments are unusable: {}", e.what()));
    }
    if (!plan) return;
    expected_test_frames_ = plan->frames_in(*test_range_);
    if (*expected_test_frames_ == 0)
      throw ParamError("test_sequence_range",
                       fmt::format("none of the frames the source announced ({}) is in the held-out range",
                                   ctx.input_description("truth")["segments"].dump()));
  }

  bool in_test_range(std::uint64_t seq) const {
    return test_range_ && test_range_->contains(seq);
  }

  static void check_shape(const Detections& det) {
    if (!scoring_adapter::check_verdicts(det)) return;
    const std::size_t n = det.size();
    if (det.clusters->boxes.size() != n || det.clusters->centroids.size() != n)
      throw std::runtime_error(fmt::format("detections of scan {}: {} verdicts for {} boxes and {} centroids",
                                           det.header.sequence, n, det.clusters->boxes.size(),
                                           det.clusters->centroids.size()));
    if (det.features && (det.features->rows() != n || det.features->values.size() != n * det.features->dimension))
      throw std::runtime_error(fmt::format("detections of scan {}: {} verdicts for {} feature values of dimension {}",
                                           det.header.sequence, n, det.features->values.size(),
                                           det.features->dimension));
  }

  // Every cluster's true label into the history (and the round's counts when it counts).
  void label_clusters(const Detections& det, const GroundTruth& truth, bool counts) {
    objects_.clear();
    for (const ObjectTruth& o : truth.objects) {
      const eval::TruthRole role = eval::truth_role(o.cls, truth_rules_);
      if (role != eval::TruthRole::Other) objects_.push_back({axis_box(o.box), role == eval::TruthRole::Human});
    }
    eval::RoundTally* tally = counts ? &rounds_[det.model_round].tally : nullptr;
    if (tally) tally->add_frame(det.header.sequence);
    std::vector<eval::ClusterMemo>& memo = history_.record(det.header.sequence);
    const bool rows = det.features != nullptr;
    for (std::size_t k = 0; k < det.size(); ++k) {
      eval::ClusterMemo m;
      const eval::AxisBox box = axis_box(det.clusters->boxes[k]);
      m.label = eval::true_label(box, objects_, min_iou_);
      if (sample_log_.is_open()) {
        m.human_iou = eval::best_human_iou(box, objects_);
        m.x = det.clusters->centroids[k][0], m.y = det.clusters->centroids[k][1];
      }
      m.called_human = det.human[k] != 0;
      m.round = det.model_round;
      m.has_row = rows;
      if (rows) m.fingerprint = eval::row_fingerprint(det.features->row(k));
      memo.push_back(m);
      if (tally) tally->add_cluster(m.label, m.called_human);
    }
  }

  void store_test_frame(FrameContext& f, const Detections& det, const GroundTruth& truth) {
    const std::uint64_t seq = det.header.sequence;
    if (test_complete_) {
      if (late_test_frames_++ == 0)
        f.stage().log().warn(
            "held-out frame {} arrived after the held-out set was complete (and models scored on it): left out; "
            "put the held-out segment first",
            seq);
      return;
    }
    if (det.size() > 0 && !det.features)
      throw std::runtime_error(
          fmt::format("held-out scan {}: the detections carry no feature rows to predict again", seq));
    if (det.features) {
      if (test_signature_.empty())
        test_signature_ = det.features->signature;
      else if (det.features->signature != test_signature_)
        throw std::runtime_error(fmt::format("held-out scan {} has features '{}' but earlier ones '{}'", seq,
                                             det.features->signature, test_signature_));
    }
    candidates_.clear();
    for (std::size_t k = 0; k < det.size(); ++k) {
      const auto& c = det.clusters->centroids[k];
      candidates_.push_back({axis_box(det.clusters->boxes[k]), std::hypot(c[0], c[1])});
    }
    truths_.clear();
    for (const ObjectTruth& o : truth.objects)
      if (auto t = eval::truth_box({o.cls, axis_box(o.box), o.centroid, o.visibility, o.point_count}, truth_rules_))
        truths_.push_back(*t);
    const std::span<const float> rows =
        det.features ? std::span<const float>(det.features->values) : std::span<const float>();
    try {
      held_out_.add_frame(candidates_, rows, det.features ? det.features->dimension : 0, truths_);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("held-out scan {}: {}", seq, e.what()));
    }
    const bool last_planned = expected_test_frames_ && held_out_.frames() >= *expected_test_frames_;
    if (last_planned || (test_range_ && test_range_->last == seq)) test_complete_ = true;
  }

  void check_samples(FrameContext& f, const char* port, std::int64_t round) {
    const auto batch = f.in_ptr<SampleBatch>(port);
    if (!batch) return;
    const std::size_t n = batch->rows();
    if (batch->values.size() != n * batch->dimension || (!batch->origins.empty() && batch->origins.size() != n))
      throw std::runtime_error(fmt::format("input '{}' (frame {}): {} labels, {} values of dimension {} and {} origins",
                                           port, batch->header.sequence, n, batch->values.size(), batch->dimension,
                                           batch->origins.size()));
    for (std::size_t i = 0; i < n; ++i) {
      const int label = batch->labels[i];
      if (batch->origins.empty()) {
        rounds_[round].tally.add_sample(label, {eval::SampleCheck::NoCluster, false});
        continue;
      }
      const SampleOrigin& o = batch->origins[i];
      if (in_test_range(o.sequence)) ++samples_on_test_frames_;
      std::uint32_t fingerprint = 0;
      if (check_rows_) fingerprint = eval::row_fingerprint(batch->row(i));
      const eval::SampleVerdict verdict =
          eval::check_sample(history_, o.sequence, o.cluster, label, check_rows_ ? &fingerprint : nullptr);
      // A sample corrects (or not) the round that classified its frame; one whose frame is
      // forgotten counts where it arrived.
      const std::int64_t its_round = verdict.round.value_or(round);
      rounds_[its_round].tally.add_sample(label, verdict);
      if (sample_log_.is_open())
        sample_log_ << fmt::format("{},{},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.3f}\n", its_round, port,
                                   batch->header.sequence, o.sequence, o.cluster, o.track, label,
                                   check_name(verdict.check), int(verdict.correction), verdict.human_iou, verdict.x,
                                   verdict.y);
    }
    if (sample_log_.is_open() && !sample_log_.flush())
      throw std::runtime_error(fmt::format("cannot write {}", sample_log_path_.string()));
  }

  // Appended as samples arrive, so a killed run keeps what it had checked.
  void open_sample_log(StageContext& ctx) {
    sample_log_path_ = output_dir_ / fmt::format("{}_samples.csv", name_);
    const bool fresh = !ctx.resuming() || !std::filesystem::exists(sample_log_path_);
    sample_log_.open(sample_log_path_, fresh ? std::ios::trunc : std::ios::app);
    if (!sample_log_) throw std::runtime_error(fmt::format("cannot open {}", sample_log_path_.string()));
    if (fresh) sample_log_ << "round,port,frame,sequence,cluster,track,label,check,correction,human_iou,x,y\n";
  }

  static const char* check_name(eval::SampleCheck c) {
    switch (c) {
      case eval::SampleCheck::True: return "true";
      case eval::SampleCheck::False: return "false";
      case eval::SampleCheck::Ambiguous: return "ambiguous";
      case eval::SampleCheck::Forgotten: return "forgotten";
      case eval::SampleCheck::NoCluster: return "no_cluster";
      case eval::SampleCheck::RowMismatch: return "row_mismatch";
    }
    return "?";
  }

  void note_training_set() {
    if (training_.version() == training_version_) return;
    training_version_ = training_.version();
    if (const auto set = training_.get())
      rounds_[std::int64_t(set->round)].training = {set->positives(), set->negatives(), set->sequence};
  }

  void note_model() {
    if (model_.version() == model_version_) return;
    model_version_ = model_.version();
    const auto model = model_.get();
    if (!model) return;
    rounds_[model->round].model = {std::string(model->family()), model->positives, model->negatives};
    if (test_range_) queue_for_scoring(model);
  }

  // Resumed: the models of the rounds before the restart, to be scored on the held-out frames too.
  void note_earlier_models() {
    if (!earlier_ || earlier_.version() == earlier_version_) return;
    earlier_version_ = earlier_.version();
    const auto earlier = earlier_.get();
    if (!earlier) return;
    for (const auto& m : earlier->models) {
      if (!m) continue;
      eval::RoundRecord& r = rounds_[m->round];
      if (!r.model) r.model = {std::string(m->family()), m->positives, m->negatives};
      if (test_range_) queue_for_scoring(m);
    }
  }

  void queue_for_scoring(const std::shared_ptr<const ClassifierModel>& m) {
    if (rounds_[m->round].test) return;
    for (const auto& p : pending_)
      if (p->round == m->round) return;
    pending_.push_back(m);
  }

  void restore_state(StageContext& ctx) {
    if (!std::filesystem::exists(state_path_)) return;
    eval::LearningState state;
    try {
      std::ifstream in(state_path_);
      state = eval::parse_state(nlohmann::json::parse(in), state_path_.string());
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(fmt::format("{}: {}", state_path_.string(), e.what()));
    }
    rounds_ = std::move(state.rounds);
    replayed_until_ = until_ = state.until;
    ctx.log().info("resumed the counts of {} rounds up to frame {} from {}", rounds_.size(), state.until,
                   state_path_.string());
  }

  // Written every kSaveEvery frames and at close, through a temporary file: a kill loses at most
  // the counts of those frames, which the resumed run counts instead.
  void save_state() {
    frames_since_saved_ = 0;
    write_file_atomically(state_path_, eval::state_json(until_, rounds_).dump() + "\n");
  }

  void note_verdict() {
    if (!gate_ || gate_.version() == gate_version_) return;
    gate_version_ = gate_.version();
    const auto v = gate_.get();
    if (!v) return;
    rounds_[v->round].gate = eval::GateFacts{v->accepted, v->reason, v->score_old, v->score_new};
    if (!v->accepted && v->candidate) {
      rounds_[v->round].model = {std::string(v->candidate->family()), v->candidate->positives, v->candidate->negatives};
      if (test_range_) queue_for_scoring(v->candidate);
    }
  }

  void score_pending_models(StageContext& ctx) {
    for (const auto& model : pending_) {
      if (held_out_.dimension() != 0 && model->dimension != held_out_.dimension())
        throw std::runtime_error(
            fmt::format("the model of round {} takes rows of dimension {}, but the held-out frames have dimension {}",
                        model->round, model->dimension, held_out_.dimension()));
      if (!test_signature_.empty() && !model->signature.empty() && model->signature != test_signature_)
        throw std::runtime_error(
            fmt::format("the model of round {} was trained on features '{}', but the held-out frames have '{}'",
                        model->round, model->signature, test_signature_));
      const auto start = std::chrono::steady_clock::now();
      eval::ModelScore s;
      s.score = held_out_.score([&](std::span<const float> rows, std::span<float> out) { model->predict(rows, out); },
                                threshold_);
      s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      s.frames = held_out_.frames();
      s.complete = test_complete_;
      ctx.log().debug("round {}: AP {:.4f} on {} held-out frames in {:.2f} ms", model->round, s.score.curve.ap,
                      s.frames, s.ms);
      ++models_scored_;
      scoring_ms_total_ += s.ms;
      scoring_ms_max_ = std::max(scoring_ms_max_, s.ms);
      rounds_[model->round].test = std::move(s);
    }
    pending_.clear();
  }

  std::string name_;
  std::filesystem::path output_dir_;
  std::filesystem::path sample_log_path_;
  std::ofstream sample_log_;
  eval::TruthRules truth_rules_;
  double min_iou_ = 0.5;
  bool check_rows_ = true, corrections_only_ = false, count_test_frames_ = false;
  std::optional<SequenceRange> test_range_;  // none: no held-out scoring
  float threshold_ = 0.5f;
  std::optional<std::uint64_t> expected_test_frames_;

  eval::LabelHistory history_{1};
  eval::HeldOutSet held_out_{eval::MatchRules{}};
  std::string test_signature_;
  bool test_complete_ = false;
  std::map<std::int64_t, eval::RoundRecord> rounds_;
  Resource<ClassifierModel> model_;
  Resource<TrainingSet> training_;
  Resource<ModelVerdict> gate_;
  Resource<EarlierModels> earlier_;
  std::uint64_t model_version_ = 0, training_version_ = 0, gate_version_ = 0, earlier_version_ = 0;
  std::filesystem::path state_path_;  // empty: no output folder
  static constexpr std::uint64_t kSaveEvery = 10;
  std::uint64_t frames_since_saved_ = 0, until_ = 0;
  std::optional<std::uint64_t> replayed_until_;  // resumed: the last frame the earlier run counted
  std::vector<std::shared_ptr<const ClassifierModel>> pending_;  // new models waiting for the held-out set
  std::uint64_t frames_ = 0, late_test_frames_ = 0, samples_on_test_frames_ = 0, models_scored_ = 0;
  double scoring_ms_total_ = 0, scoring_ms_max_ = 0;
  // Reused between frames.
  std::vector<eval::LabelledObject> objects_;
  std::vector<eval::Candidate> candidates_;
  std::vector<eval::TruthBox> truths_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(eval_learning, "Online learning per round: P-N experts, stability, held-out AP (paper Sec. 7.2-7.3)") {
  registrar.add<pnlidar::plugins::LearningEvaluator>("eval.learning");
}
