#include "expert_stages.h"

#include <stdexcept>

namespace pnlidar::plugins::trajectory {

namespace {

void declare_ports(Contract& c, const char* label) {
  c.input<TrackList>("tracks", "the tracker's live tracks (TrackPoint.cluster: the cluster of this frame that "
                               "updated it) and the histories of those it deleted this frame");
  c.input<Detections>("detections", "the classifier's verdicts on the same frame's clusters, with their features");
  c.output<SampleBatch>("samples", label);
}

tx::NegativeRules static_tests_from(const Params& p) {
  tx::NegativeRules r;
  r.max_path = p.get<double>("max_path");
  r.per_step = p.get<std::string>("path_measure") == "step";
  r.max_speed = p.get<double>("max_speed");
  r.max_variance = p.get<double>("max_variance");
  r.min_duration = p.get<double>("min_duration");
  r.min_entries = std::size_t(p.get<std::int64_t>("min_entries"));
  r.max_spread = p.get<double>("max_spread");
  r.still_lifetime = p.get<double>("still_lifetime");
  r.still_radius = p.get<double>("still_radius");
  r.still_extent_margin = p.get<double>("still_extent_margin");
  r.require_human = p.get<bool>("require_human");
  r.max_probability = p.get<double>("max_probability");
  return r;
}

tx::PositiveRules positive_rules_from(const Params& p) {
  tx::PositiveRules r = motion_tests_from(p);
  r.require_human = p.get<bool>("require_human");
  r.per_cluster_variance = p.get<bool>("per_cluster_variance");
  r.carry_time = p.get<double>("carry_time");
  r.max_height_change = p.get<double>("max_height_change");
  r.max_width_ratio = p.get<double>("max_width_ratio");
  r.min_probability = p.get<double>("min_probability");
  r.escort_distance = p.get<double>("escort_distance");
  r.escort_height = p.get<double>("escort_height");
  r.max_median_width = p.get<double>("max_median_width");
  return r;
}

}  // namespace

template <>
void PositiveExpertStage::declare(Contract& c) {
  c.doc("P-expert (Sec. 5.2, eqs. 10-12): the clusters classified non-human on human-like trajectories become "
        "positive samples")
      .category(Category::Expert);
  declare_ports(c, "positives (+1, expert \"p\"): rows of clusters of earlier or this frame; only non-empty batches");
  declare_max_entries(c);
  declare_max_track_samples(c);
  declare_motion_tests(c);
  c.param<bool>("require_human", true)
      .doc("a trajectory counts only if at least one of its clusters was classified human, and then only its "
           "non-human clusters become positives; false: every cluster of a human-like trajectory does (the "
           "paper's online learning without the experts, Sec. 7.3.2)");
  c.param<bool>("per_cluster_variance", true)
      .doc("a cluster whose own var_x + var_y exceeds max_variance is never a sample, even on an accepted "
           "trajectory (Fig. 7's red-crossed sample)");
  c.param<double>("carry_time", 0.0)
      .at_least(0)
      .unit("s")
      .doc("for this long after a track's last accepted judgement its new clusters are positives too, so that a "
           "person who walked and then stopped is learnt standing (0: only while the window is accepted, the "
           "paper)");
  c.param<double>("max_height_change", 0.0)
      .at_least(0)
      .unit("m")
      .doc("a cluster whose box height differs from the median of the track's buffered clusters by more than "
           "this is no sample: a part of a person, or a person merged with what stood beside them (0: no such "
           "test, the paper)");
  c.param<double>("max_width_ratio", 0.0)
      .at_least(0)
      .doc("a cluster whose box's horizontal diagonal is more than this many times the median of the track's "
           "buffered clusters, or less than its inverse, is no sample: a person merged with a neighbour or with "
           "what they passed, or a sliver of one (0: no such test, the paper; otherwise >= 1)");
  c.param<double>("min_probability", 0.0)
      .range(0, 1)
      .doc("agreement: a cluster the classifier gave a P(human) below this is held back, not given out: the model "
           "in use contradicts the expert with high confidence (0: none, the paper)");
  c.param<double>("escort_distance", 0.0)
      .at_least(0)
      .unit("m")
      .doc("a track that keeps within this of another track over its latest min_duration, and whose median height "
           "is escort_height or more below that track's, is refused: a trolley, a pram or a child a person pushes "
           "or leads walks like a person (0: no such test, the paper)");
  c.param<double>("escort_height", tx::PositiveRules{}.escort_height)
      .at_least(0)
      .unit("m")
      .doc("how much taller the track beside it must be (median box heights) for escort_distance to refuse a "
           "track; two adults side by side are not refused");
  c.param<double>("max_median_width", 0.0)
      .at_least(0)
      .unit("m")
      .doc("a track whose clusters' median box width (horizontal diagonal) is above this is refused: two or "
           "three people walking side by side as one cluster (0: no such test, the paper)");
}

template <>
void NegativeExpertStage::declare(Contract& c) {
  const tx::NegativeRules d;
  c.doc("N-expert (Sec. 5.2, eq. 13): the clusters classified human on static trajectories become negative samples")
      .category(Category::Expert);
  declare_ports(c, "negatives (-1, expert \"n\"): rows of clusters of earlier or this frame; only non-empty batches");
  declare_max_entries(c);
  declare_max_track_samples(c);
  c.param<double>("max_path", d.max_path)
      .at_least(0)
      .unit("m")
      .doc("r_max of eq. 13: with path_measure step, every step r_k between consecutive judged entries is at most "
           "this; with total, their sum is");
  c.param("path_measure", "step").choices({"step", "total"})
      .doc("step: eq. 13 as written (each r_k <= r_max); total: the authors' code (the sum of the steps <= r_max)");
  c.param<double>("max_speed", d.max_speed)
      .at_least(0)
      .unit("m/s")
      .doc("v_max of eq. 13: the mean of hypot(vx, vy) over the judged entries is at most this");
  c.param<double>("max_variance", d.max_variance)
      .above(0)
      .unit("m^2")
      .doc("sigma_max^2 of eq. 13: the mean of var_x + var_y over the judged entries is at most this");
  c.param<double>("min_duration", d.min_duration)
      .at_least(0)
      .unit("s")
      .doc("the judged entries are the latest ones that span at least this long (or number min_entries, "
           "whichever needs fewer)");
  c.param<std::int64_t>("min_entries", std::int64_t(d.min_entries))
      .range(2, 1000000)
      .doc("or the judged entries are the latest this many, whichever needs fewer (the authors judge a track once "
           "it has more than 30 entries)");
  c.param<double>("max_spread", d.max_spread)
      .at_least(0)
      .unit("m")
      .doc("every judged position lies within this of their mean: the paper's premise that a person is never "
           "completely still, as a test (0: none, eq. 13 alone)");
  c.param<double>("still_lifetime", d.still_lifetime)
      .at_least(0)
      .unit("s")
      .doc("a negative only from a track observed for at least this long since it was born, every position of "
           "which lay within still_radius of the first, and all of whose views fit within its largest "
           "(still_extent_margin) (0: no such rule, the paper)");
  c.param<double>("still_radius", d.still_radius)
      .at_least(0)
      .unit("m")
      .doc("how far from where it was born a track may ever have been and still count as still since birth "
           "(0: no such test; then still_extent_margin must be set)");
  c.param<double>("still_extent_margin", d.still_extent_margin)
      .at_least(0)
      .unit("m")
      .doc("still since birth, judged by the views: the union of the boxes of the track's clusters since its "
           "birth is at most this much wider or deeper (world frame) than its widest and deepest single box. "
           "A still object partly hidden by walkers shows parts of itself; a person who steps moves the box "
           "(0: no such test)");
  c.param<bool>("require_human", d.require_human)
      .doc("only the clusters classified human become negatives (the paper: false positives corrected); false: "
           "every cluster of an accepted track, what is already right too");
  c.param<double>("max_probability", d.max_probability)
      .range(0, 1)
      .doc("agreement: a cluster the classifier gave a P(human) above this is held back, not given out: the model "
           "in use is sure it is a person (1: none, the paper)");
}

template <>
void PositiveExpertStage::validate(const Params& p, std::vector<ParamIssue>& issues) {
  validate_motion_tests(p, issues);
  if (p.get<double>("min_probability") >= 1)
    issues.push_back({"min_probability", "must be below 1: every cluster would be held back"});
  const double ratio = p.get<double>("max_width_ratio");
  if (ratio > 0 && ratio < 1)
    issues.push_back({"max_width_ratio", "must be 0 (no test) or at least 1: a ratio below 1 refuses every cluster"});
}

template <>
void NegativeExpertStage::validate(const Params& p, std::vector<ParamIssue>& issues) {
  if (auto problem = static_tests_from(p).problem())
    issues.push_back({problem->starts_with("still_extent")      ? "still_extent_margin"
                      : problem->starts_with("still")           ? "still_radius"
                      : problem->starts_with("max_probability") ? "max_probability"
                                                                : "min_entries",
                      *problem});
}

template <ExpertKind K>
void TrajectoryExpertStage<K>::open(StageContext& ctx, const Params& p) {
  tx::TrajectoryExpert::Rules rules;
  if constexpr (K == ExpertKind::Positive)
    rules = positive_rules_from(p);
  else
    rules = static_tests_from(p);
  try {
    expert_.emplace(rules, std::size_t(p.get<std::int64_t>("max_entries")),
                    tx::SampleLimits{std::size_t(p.get<std::int64_t>("max_track_samples")),
                                     p.get<double>("min_sample_interval")});
  } catch (const std::invalid_argument& e) {
    throw ParamError("max_entries", e.what());
  }
  features_ = {};
  features_.announce(ctx.input_features("detections"));
  if (features_.known())
    ctx.describe_features("samples", features_.description());
}

template <ExpertKind K>
void TrajectoryExpertStage<K>::process(FrameContext& f) {
  const TrackList& tracks = f.in<TrackList>("tracks");
  const Detections& detections = f.in<Detections>("detections");
  check_frame(tracks, detections, true);
  features_.check(*detections.features);
  ++frames_;
  expert_->begin_frame(features_.dimension());
  feed(*expert_, tracks, detections, true);
  expert_->end_frame();
  const auto samples = expert_->samples();
  if (samples.empty()) return;
  SampleBatch& batch = start_batch(f, tracks.header, features_);
  for (std::size_t k = 0; k < samples.size(); ++k)
    add_sample(batch, expert_->sample_row(k), kLabel,
               {samples[k].sequence, samples[k].cluster, samples[k].track, kExpert, float(samples[k].evidence)});
  ++batches_;
}

template <ExpertKind K>
void TrajectoryExpertStage<K>::reset() {
  if (expert_) expert_->reset();
}

template <ExpertKind K>
nlohmann::json TrajectoryExpertStage<K>::metrics() const {
  if (!expert_) return nullptr;
  nlohmann::json m = counters_json(expert_->counters());
  m["kind"] = "expert";
  m["expert"] = kExpert;
  m["frames"] = frames_;
  m["batches"] = batches_;
  if constexpr (K == ExpertKind::Positive) {
    m["failed"]["never_human"] = expert_->counters().failed_never_human;
    m["failed"]["escorted"] = expert_->counters().failed_escorted;
    m["failed"]["too_wide"] = expert_->counters().failed_too_wide;
    m["carried"] = expert_->counters().carried;
    m["inconsistent_height"] = expert_->counters().inconsistent_height;
    m["inconsistent_width"] = expert_->counters().inconsistent_width;
  }
  return m;
}

template class TrajectoryExpertStage<ExpertKind::Positive>;
template class TrajectoryExpertStage<ExpertKind::Negative>;

}  // namespace pnlidar::plugins::trajectory
