// trackers.ukf: people on the floor plane, tracked from cluster centroids in the world frame
// (paper Sec. 4.2): constant-velocity UKF or Kalman filter, GNN association.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pnlidar/trackers/multi_target_tracker.h"
#include "core/person_evidence.h"
#include "core/person_identity.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/clusters.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/floor_transform.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar::plugins {

namespace {

namespace trk = pnlidar::tracking;

std::array<double, 2> pair_of(const Params& p, const char* name) {
  const auto v = p.get<std::vector<double>>(name);
  return {v.at(0), v.at(1)};
}

trk::TrackerConfig config_from(const Params& p) {
  trk::TrackerConfig c;
  c.filter = p.get<std::string>("filter") == "kalman" ? trk::FilterKind::Kalman : trk::FilterKind::Ukf;
  c.association = p.get<std::string>("association") == "greedy" ? trk::AssociationKind::Greedy
                                                                 : trk::AssociationKind::Hungarian;
  if (p.get<std::string>("observation") == "cartesian") {
    const auto [sx, sy] = pair_of(p, "cartesian_noise");
    c.observation = trk::ObservationModel::cartesian(sx, sy);
  } else {
    const auto [sb, sr] = pair_of(p, "polar_noise");
    c.observation = trk::ObservationModel::polar(sb, sr);
  }
  const auto [qx, qy] = pair_of(p, "process_noise");
  c.process = {qx, qy};
  const auto sigma = p.get<std::vector<double>>("sigma_points");
  c.sigma = {sigma.at(0), sigma.at(1), sigma.at(2)};
  c.gate_probability = p.get<double>("gate_probability");
  c.correlation_log = p.get<bool>("correlation_log");
  c.birth_hits = p.get<int>("birth_hits");
  c.birth_max_gap = p.get<int>("birth_max_gap");
  c.max_misses = p.get<int>("max_misses");
  c.max_position_variance = p.get<double>("max_position_variance");
  c.reach = p.get<double>("reach");
  c.reach_growth = p.get<double>("reach_growth");
  c.history_length = std::size_t(p.get<std::int64_t>("history_length"));
  return c;
}

trk::RelinkRules relink_rules_from(const Params& p) {
  trk::RelinkRules r;
  r.max_gap = p.get<double>("person_relink_seconds");
  r.max_distance = p.get<double>("person_relink_distance");
  r.max_speed = p.get<double>("person_relink_speed");
  r.spread = p.get<double>("person_relink_spread");
  return r;
}

trk::PersonRules person_rules_from(const Params& p) {
  trk::PersonRules r;
  r.confirm = p.get<double>("person_confirm");
  r.release = p.get<double>("person_release");
  r.min_votes = std::uint32_t(p.get<std::int64_t>("person_min_votes"));
  r.max_evidence = p.get<double>("person_max_evidence");
  r.probability_floor = p.get<double>("person_probability_floor");
  return r;
}

TrackPoint to_point(const trk::TrackSample& s) {
  return {s.sequence, s.stamp, s.x, s.y, s.vx, s.vy, s.var_x, s.var_y, s.cov_xy, s.cluster};
}

TrackHistory history_of(const trk::Track& t) {
  TrackHistory h;
  h.id = t.id;
  h.points.reserve(t.history.size());
  for (std::size_t i = 0; i < t.history.size(); ++i) h.points.push_back(to_point(t.history[i]));
  return h;
}

// Where a track was last observed (its last sample with a cluster; its birth sample else).
trk::LastSeen last_seen_of(const trk::Track& t) {
  std::size_t k = t.history.size();
  while (k > 1 && t.history[k - 1].cluster < 0) --k;
  const TrackPoint p = to_point(t.history[k - 1]);
  return {p.stamp, p.x, p.y, p.vx, p.vy};
}


}  // namespace

class UkfTrackerStage : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Multi-target tracker of cluster centroids on the floor: constant-velocity UKF (or Kalman), "
          "GNN association (Hungarian or greedy), chi-square gating (paper Sec. 4.2)")
        .category(Category::Tracker);
    c.input<ClusterList>("clusters", "clusters whose centroids are observed; header.sensor_pose places them in the world");
    c.input<Detections>("detections", "the classifier's verdicts on the same clusters; read only with observe: human")
        .optional_port();
    c.output<TrackList>("tracks", "live tracks, and the histories of the tracks deleted this frame (at the end of "
                                  "the stream: of every track still alive)");
    c.output<TrackList>("people", "the live tracks the classifier's votes confirm as people, and the histories of "
                                  "the ended tracks that were people at some time of their life");
    c.param("filter", "ukf").choices({"ukf", "kalman"})
        .doc("ukf: unscented Kalman filter (any observation model); kalman: linear filter, cartesian observations only");
    c.param("observation", "polar").choices({"polar", "cartesian"})
        .doc("polar: bearing and range from the sensor's world pose (eq. 6); cartesian: world x, y");
    c.param("process_noise", std::vector<double>{1.4, 1.4}).length(2, 2).at_least(0).unit("m/s^2")
        .doc("[sigma_x, sigma_y]: white-acceleration standard deviations of the constant-velocity model (eq. 7)");
    c.param("polar_noise", std::vector<double>{0.01, 0.1}).length(2, 2).above(0).unit("rad, m")
        .doc("[sigma_bearing, sigma_range] of a centroid, polar model");
    c.param("cartesian_noise", std::vector<double>{0.1, 0.1}).length(2, 2).above(0).unit("m")
        .doc("[sigma_x, sigma_y] of a centroid, cartesian model");
    c.param("association", "hungarian").choices({"hungarian", "greedy"})
        .doc("hungarian: optimal global nearest neighbour; greedy: repeatedly the smallest cost (the authors' NN)");
    c.param<double>("gate_probability", 0.99).above(0).below(1)
        .doc("chi-square gate: a pair is allowed when d^2 <= -2 ln(1 - p) (2 dof; 0.99 -> 9.21)");
    c.param<bool>("correlation_log", true)
        .doc("association cost d^2 + ln|S| (the authors' correlation log) instead of d^2");
    c.param<std::int64_t>("birth_hits", 4).range(1, 1000)
        .doc("consistent observations that make a track (the authors' seq_size)");
    c.param<std::int64_t>("birth_max_gap", 3).range(1, 1000).unit("frames")
        .doc("most frames between successive observations of a candidate (3 = the authors' seq_time 0.3 s at 10 Hz)");
    c.param<std::int64_t>("max_misses", 20).range(0, 1000000).unit("frames")
        .doc("a track is deleted after this many consecutive frames without an observation; 0: never by misses");
    c.param<double>("reach", 0.0).at_least(0).unit("m")
        .doc("a track only takes an observation within this distance of its predicted position (plus reach_growth "
             "for each second it has been unseen), whatever its covariance; 0: the chi-square gate alone (the paper)");
    c.param<double>("reach_growth", 0.0).at_least(0).unit("m/s")
        .doc("reach grows by this for each second since the track was last observed");
    c.param<double>("max_position_variance", 1.0).above(0).unit("m^2")
        .doc("a track is deleted when var_x + var_y exceeds this (the authors' std_limit^2)");
    c.param<std::int64_t>("history_length", 600).range(1, 10000000).unit("frames")
        .doc("samples kept per track (the oldest go first); ended tracks carry these");
    c.param<std::int64_t>("min_points", 1).at_least(1).doc("clusters with fewer points are not observed");
    c.param("observe", "all").choices({"all", "human"})
        .doc("all: every cluster (the paper: the tracker is independent of the classifier); human: only clusters "
             "the detections input flags human");
    c.param("sigma_points", std::vector<double>{1.0, 2.0, 0.0}).length(3, 3)
        .doc("[alpha, beta, kappa] of the scaled unscented transform (n = 4)");
    declare_person_rules(c);
  }

  // The people output: each cluster that updates a track votes ln(p / (1 - p)) of its P(human)
  // (from the detections input); see core/person_evidence.h.
  static void declare_person_rules(Contract& c) {
    const trk::PersonRules d;
    c.param<double>("person_confirm", d.confirm).unit("log-odds")
        .doc("a track becomes a person when its summed votes reach this (4: P = 0.98), after person_min_votes votes");
    c.param<double>("person_release", d.release).unit("log-odds")
        .doc("a person stops being one when its summed votes fall below this (0: P = 0.5); below person_confirm");
    c.param<std::int64_t>("person_min_votes", d.min_votes).range(1, 100000)
        .doc("classifier votes (clusters with a probability that updated the track) before it can be a person");
    c.param<double>("person_max_evidence", d.max_evidence).above(0).unit("log-odds")
        .doc("the summed votes are clamped to [-this, this], so that a long history can still be overturned");
    const trk::RelinkRules r;
    c.param<std::int64_t>("person_relink_misses", 5).range(1, 1000000).unit("frames")
        .doc("a live person unobserved for at least this many consecutive frames may pass its identity to a new "
             "person found where it would be (the track then ends)");
    c.param<double>("person_relink_seconds", r.max_gap).at_least(0).unit("s")
        .doc("a new person within person_relink_distance of where a person lost this long ago would be keeps that "
             "person's id on the people output; 0: never");
    c.param<double>("person_relink_distance", r.max_distance).above(0).unit("m")
        .doc("how far from the lost person's predicted position a new person may appear and still be that person");
    c.param<double>("person_relink_spread", r.spread).at_least(0).unit("m/s")
        .doc("person_relink_distance grows by this for each second the lost person has been unseen");
    c.param<double>("person_relink_speed", r.max_speed).at_least(0).unit("m/s")
        .doc("the lost person's last velocity is capped at this for the prediction");
    c.param<double>("person_probability_floor", d.probability_floor).above(0).below(0.5)
        .doc("P(human) is clamped to [floor, 1 - floor] before its log-odds are taken: one scan weighs at most "
             "ln((1 - floor) / floor) (4.6 for 0.01)");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    for (const auto& problem : config_from(p).problems()) issues.push_back({problem.field, problem.message});
    for (const auto& problem : person_rules_from(p).problems()) issues.push_back({problem.field, problem.message});
    for (const auto& problem : relink_rules_from(p).problems()) issues.push_back({problem.field, problem.message});
  }

  void open(StageContext& ctx, const Params& p) override {
    log_ = &ctx.log();
    try {
      tracker_ = std::make_unique<trk::MultiTargetTracker>(config_from(p));
    } catch (const std::invalid_argument& e) {
      throw ParamError("filter", e.what());
    }
    try {
      people_ = std::make_unique<trk::PersonEvidence>(person_rules_from(p));
    } catch (const std::invalid_argument& e) {
      throw ParamError("person_confirm", e.what());
    }
    identities_ = std::make_unique<trk::PersonIdentities>(relink_rules_from(p));
    relink_misses_ = p.get<std::int64_t>("person_relink_misses");
    min_points_ = std::size_t(p.get<std::int64_t>("min_points"));
    observe_human_ = p.get<std::string>("observe") == "human";
  }

  void process(FrameContext& f) override {
    const ClusterList& in = f.in<ClusterList>("clusters");
    const std::uint64_t seq = in.header.sequence;
    if (in.offsets.empty() || in.offsets.front() != 0 || in.offsets.back() != in.indices.size() ||
        !std::is_sorted(in.offsets.begin(), in.offsets.end()))
      throw std::runtime_error(fmt::format("frame {}: the cluster list is malformed (its offsets do not delimit its indices)", seq));
    const bool has_centroids = in.centroids.size() == in.size();
    if (!has_centroids && in.size() > 0 && !in.cloud)
      throw std::runtime_error(fmt::format("frame {}: the cluster list has no centroids and no cloud to compute them from", seq));
    const std::shared_ptr<const Detections> detections = detections_of(f, in);

    const Pose3 pose = in.header.has_pose ? in.header.sensor_pose : Pose3{};
    const FloorTransform to_world(pose);
    observations_.clear();
    for (std::size_t k = 0; k < in.size(); ++k) {
      const auto members = in.points_of(k);
      if (members.size() < min_points_) continue;
      if (observe_human_ && !detections->human[k]) continue;
      const std::array<float, 3> c = has_centroids ? in.centroids[k] : centroid_of(*in.cloud, members, seq, k);
      trk::Observation o;
      o.cluster = std::int32_t(k);
      to_world.apply(c, o.x, o.y);
      observations_.push_back(o);
    }

    const trk::StepResult& r =
        tracker_->step({seq, in.header.stamp, {pose.x, pose.y, pose.yaw}, observations_});
    if (r.verdict != trk::FrameVerdict::Accepted)
      warn("frame {} (stamp {:.6f}): {}; its {} observations are ignored", seq, in.header.stamp,
           trk::to_string(r.verdict), r.rejected_observations);
    else if (r.rejected_observations > 0)
      warn("frame {}: {} cluster centroids are not finite and are ignored", seq, r.rejected_observations);
    if (detections) vote(*detections, seq);
    last_header_ = in.header;
    emit(f, in.header, r.ended);
  }

  // The end of the stream: every track still alive ends here, on both outputs, in one more
  // list with the last frame's header and no live tracks.
  void finish(FrameContext& f) override {
    if (!last_header_) return;  // no frame ever arrived: nothing was tracked
    auto& all = f.emplace<TrackList>("tracks");
    auto& people = f.emplace<TrackList>("people");
    all.header = people.header = *last_header_;
    for (const trk::Track& t : tracker_->tracks()) {
      all.ended.push_back(history_of(t));
      if (people_->state(t.id).ever_person) end_person(people, all.ended.back(), t);
    }
    flushed_ = all.ended.size();
    flushed_people_ = people.ended.size();
  }

  void reset() override {
    if (tracker_) tracker_->reset();
    if (people_) people_->reset();
    if (identities_) identities_->reset();
  }

  nlohmann::json metrics() const override {
    if (!tracker_) return nullptr;
    const trk::TrackerCounters& c = tracker_->counters();
    return {{"kind", "tracker"},
            {"frames", c.frames},
            {"tracks_born", c.tracks_born},
            {"tracks_ended", c.tracks_ended},
            {"ended_by_variance", c.ended_by_variance},
            {"ended_by_misses", c.ended_by_misses},
            {"ended_by_takeover", c.ended_by_takeover},
            {"live_at_end", tracker_->tracks().size()},
            {"max_live", c.max_live},
            {"mean_live", c.frames ? double(c.live_sum) / double(c.frames) : 0.0},
            {"observations", c.observations},
            {"matched_observations", c.matched},
            {"rejected_observations", c.rejected_observations},
            {"rejected_frames", c.rejected_frames},
            {"covariance_repairs", c.covariance_repairs},
            {"ended_at_end_of_stream", flushed_},
            {"person_votes", person_votes_},
            {"unvoted_observations", unvoted_},
            {"people_confirmed", people_confirmed_},
            {"people_released", people_released_},
            {"people_relinked", identities_ ? identities_->relinked() : 0},
            {"people_ended_at_end_of_stream", flushed_people_}};
  }

 private:
  // The detections when they arrived (always needed with observe: human), checked against
  // the clusters they should judge.
  std::shared_ptr<const Detections> detections_of(const FrameContext& f, const ClusterList& in) const {
    const std::uint64_t seq = in.header.sequence;
    auto d = f.in_ptr<Detections>("detections");
    if (!d) {
      if (observe_human_)
        throw std::runtime_error(fmt::format("frame {}: observe: human needs the detections input, and none arrived", seq));
      return d;
    }
    if (d->human.size() != in.size() || d->probability.size() != in.size())
      throw std::runtime_error(fmt::format("frame {}: the detections judge {} clusters ({} probabilities) but the "
                                           "cluster list has {}", seq, d->human.size(), d->probability.size(),
                                           in.size()));
    return d;
  }

  // Each track a cluster updated this frame gets that cluster's P(human) as a vote. A frame the
  // tracker rejected updated nothing (its tracks' last sample is older) and gives no vote.
  void vote(const Detections& d, std::uint64_t seq) {
    for (const trk::Track& t : tracker_->tracks()) {
      const trk::TrackSample& now = t.history.back();
      if (now.sequence != seq || now.cluster < 0) continue;
      const bool was = people_->is_person(t.id);
      if (!people_->vote(t.id, d.probability[std::size_t(now.cluster)])) {
        ++unvoted_;
        continue;
      }
      ++person_votes_;
      const trk::PersonState s = people_->state(t.id);
      if (!was && s.person) ++people_confirmed_;
      if (was && !s.person) ++people_released_;
    }
  }

  // Both outputs of a frame: every live track and the deleted ones on `tracks`; the people
  // among them on `people` (a deleted track that ever was a person ends there too).
  void emit(FrameContext& f, const FrameHeader& header, const std::vector<trk::Track>& ended) {
    auto& all = f.emplace<TrackList>("tracks");
    auto& people = f.emplace<TrackList>("people");
    all.header = people.header = header;
    // The ended first: a person found again this frame may take over a lost one's id.
    all.ended.reserve(ended.size());
    for (const trk::Track& t : ended) end_outputs(all, people, t);
    // Identities next: a person found again supersedes the lost track it continues, which
    // then ends at once (it followed nobody for a while, and must not come back as a
    // second track of the same person).
    for (const trk::Track& t : tracker_->tracks())
      if (people_->is_person(t.id)) identities_->identity(t.id, last_seen_of(t), lost_sight_of(t));
    taken_over_.clear();
    for (const trk::Track& t : tracker_->tracks())
      if (identities_->superseded(t.id)) taken_over_.push_back(t.id);
    for (const std::int64_t id : taken_over_)
      if (const auto t = tracker_->end_track(id)) end_outputs(all, people, *t);
    all.tracks.reserve(tracker_->tracks().size());
    for (const trk::Track& t : tracker_->tracks()) {
      all.tracks.push_back({t.id, to_point(t.history.back()), t.age, t.misses, t.hits});
      if (!people_->is_person(t.id)) continue;
      people.tracks.push_back(all.tracks.back());
      people.tracks.back().id = identities_->identity(t.id, last_seen_of(t), lost_sight_of(t));
    }
  }

  void end_outputs(TrackList& all, TrackList& people, const trk::Track& t) {
    all.ended.push_back(history_of(t));
    if (people_->state(t.id).ever_person) end_person(people, all.ended.back(), t);
    people_->forget(t.id);
  }

  // Unobserved long enough that a new person found where it would be is more likely it than
  // the track is: a track that missed a scan or two usually picks its person up again.
  bool lost_sight_of(const trk::Track& t) const { return std::int64_t(t.misses) >= relink_misses_; }

  // A track that was a person ended: on `people` under its person id, which may pass on.
  void end_person(TrackList& people, const TrackHistory& history, const trk::Track& t) {
    people.ended.push_back(history);
    people.ended.back().id = identities_->lost(t.id, last_seen_of(t));
  }

  static std::array<float, 3> centroid_of(const PointCloud& cloud, std::span<const std::uint32_t> members,
                                          std::uint64_t seq, std::size_t k) {
    double sum[3] = {0, 0, 0};
    for (std::uint32_t i : members) {
      if (i >= cloud.points.size())
        throw std::runtime_error(fmt::format("frame {}: cluster {} indexes point {} of a {}-point cloud", seq, k, i,
                                             cloud.points.size()));
      const Point& q = cloud.points[i];
      sum[0] += q.x, sum[1] += q.y, sum[2] += q.z;
    }
    const double n = members.empty() ? 1.0 : double(members.size());
    return {float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)};
  }

  // Rejections can repeat every frame (a clock that went back stays behind for a while):
  // the first few are told, then one in a hundred.
  template <class... A>
  void warn(fmt::format_string<A...> text, A&&... a) {
    ++warnings_;
    if (warnings_ <= 10 || warnings_ % 100 == 0) {
      log_->warn(text, std::forward<A>(a)...);
      if (warnings_ == 10) log_->warn("further warnings of this kind: one in a hundred");
    }
  }

  std::unique_ptr<trk::MultiTargetTracker> tracker_;
  std::unique_ptr<trk::PersonEvidence> people_;
  std::unique_ptr<trk::PersonIdentities> identities_;
  std::vector<std::int64_t> taken_over_;  // live tracks superseded this frame
  std::optional<FrameHeader> last_header_;  // of the last frame, for the end-of-stream lists
  std::uint64_t person_votes_ = 0, unvoted_ = 0, people_confirmed_ = 0, people_released_ = 0;
  std::uint64_t flushed_ = 0, flushed_people_ = 0;
  const Logger* log_ = nullptr;
  std::size_t min_points_ = 1;
  std::int64_t relink_misses_ = 5;
  bool observe_human_ = false;
  std::uint64_t warnings_ = 0;
  std::vector<trk::Observation> observations_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(trackers_ukf, "Multi-target UKF tracker with global nearest neighbour association (Yan et al. 2020, Sec. 4.2)") {
  registrar.add<pnlidar::plugins::UkfTrackerStage>("trackers.ukf");
}
