#include "random_stage.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/random_pick.h"

namespace pnlidar::plugins::trajectory {

void RandomNegativesStage::declare(Contract& c) {
  c.doc("No-expert baseline (Sec. 7.3.2): random clusters of each frame become negative samples, unchecked")
      .category(Category::Expert);
  c.input<Detections>("detections", "the frame's clusters, with their features");
  c.input<TrackList>("tracks", "the tracker's output for the same frame: with exclude: human_like, clusters on "
                               "human-like tracks are not drawn; also names each sample's track")
      .optional_port();
  c.output<SampleBatch>("samples", "negatives (-1, expert \"random\"); only non-empty batches");
  c.param<std::int64_t>("per_frame", 1).range(1, 1000000).doc("clusters drawn per frame, at most");
  c.param<std::int64_t>("total", 0).at_least(0).doc("negatives drawn in all, at most (0: no limit)");
  c.param("exclude", "human_like")
      .choices({"human_like", "none"})
      .doc("human_like: never draw a cluster that updated a live track whose buffered trajectory passes the "
           "P-expert's motion tests below (needs the tracks input); none: any cluster");
  declare_max_entries(c);
  declare_motion_tests(c);
}

void RandomNegativesStage::validate(const Params& p, std::vector<ParamIssue>& issues) {
  validate_motion_tests(p, issues);
}

void RandomNegativesStage::open(StageContext& ctx, const Params& p) {
  seed_ = ctx.seed();
  per_frame_ = std::size_t(p.get<std::int64_t>("per_frame"));
  total_ = std::uint64_t(p.get<std::int64_t>("total"));
  exclude_human_like_ = p.get<std::string>("exclude") == "human_like";
  tx::PositiveRules motion = motion_tests_from(p);
  motion.require_human = false;  // the motion alone says "human-like"; no classifier is asked
  human_like_.emplace(motion, std::size_t(p.get<std::int64_t>("max_entries")));
  features_ = {};
  features_.announce(ctx.input_features("detections"));
  if (features_.known())
    ctx.describe_features("samples", features_.description());
  reset();
}

void RandomNegativesStage::process(FrameContext& f) {
  const Detections& d = f.in<Detections>("detections");
  const std::uint64_t seq = d.header.sequence;
  const std::shared_ptr<const TrackList> tracks = f.in_ptr<TrackList>("tracks");
  if (exclude_human_like_ && !tracks)
    throw std::runtime_error(fmt::format(
        "frame {}: exclude: human_like needs the tracks input, and none arrived (wire it, or set exclude: none)", seq));
  if (tracks) {
    check_frame(*tracks, d, true);
  } else if (!d.features || d.features->rows() != d.size() || d.human.size() != d.size()) {
    throw std::runtime_error(fmt::format("frame {}: the detections carry no feature row per cluster", seq));
  }
  features_.check(*d.features);
  ++frames_;

  const std::size_t n = d.size();
  track_of_.assign(n, -1);
  excluded_now_.assign(n, 0);
  if (tracks) mark_tracks(*tracks, d);
  candidates_.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (!excluded_now_[k]) candidates_.push_back(std::uint32_t(k));
  eligible_ += candidates_.size();

  std::size_t want = per_frame_;
  if (total_ > 0) want = std::size_t(std::min<std::uint64_t>(want, total_ - std::min(total_, samples_)));
  if (want == 0 || candidates_.empty()) return;
  tx::keep_random(candidates_, want, rng_);
  std::sort(candidates_.begin(), candidates_.end());
  SampleBatch& batch = start_batch(f, d.header, features_);
  for (std::uint32_t k : candidates_)
    add_sample(batch, d.features->row(k), -1, {seq, std::int32_t(k), track_of_[k], "random"});
  samples_ += candidates_.size();
  ++batches_;
}

void RandomNegativesStage::mark_tracks(const TrackList& tracks, const Detections& d) {
  const std::uint64_t seq = tracks.header.sequence;
  auto note = [&](std::int64_t id, const TrackPoint& p) {
    if (p.sequence == seq && p.cluster >= 0) track_of_[std::size_t(p.cluster)] = id;
  };
  for (const TrackHistory& h : tracks.ended)
    if (!h.points.empty()) note(h.id, h.points.back());
  if (!exclude_human_like_) {
    for (const TrackState& t : tracks.tracks) note(t.id, t.now);
    return;
  }
  human_like_->begin_frame(0);
  feed(*human_like_, tracks, d, false);
  human_like_->end_frame();
  for (const TrackState& t : tracks.tracks) {
    note(t.id, t.now);
    if (t.now.sequence == seq && t.now.cluster >= 0 && human_like_->accepted_now(t.id)) {
      excluded_now_[std::size_t(t.now.cluster)] = 1;
      ++excluded_;
    }
  }
}

void RandomNegativesStage::reset() {
  rng_.seed(seed_);
  if (human_like_) human_like_->reset();
}

nlohmann::json RandomNegativesStage::metrics() const {
  nlohmann::json m = {{"kind", "expert"},   {"expert", "random"},   {"frames", frames_},
                      {"samples", samples_}, {"batches", batches_}, {"eligible", eligible_},
                      {"excluded_human_like", excluded_}};
  if (human_like_) m["human_like_trajectories"] = human_like_->counters().trajectories_accepted;
  return m;
}

}  // namespace pnlidar::plugins::trajectory
