#include "pnlidar/trackers/multi_target_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pnlidar::tracking {

namespace {

bool finite_pose(const SensorPose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

}  // namespace

const char* to_string(FrameVerdict v) {
  switch (v) {
    case FrameVerdict::Accepted: return "accepted";
    case FrameVerdict::BadStamp: return "stamp is not finite";
    case FrameVerdict::BadPose: return "sensor pose is not finite";
    case FrameVerdict::TimeWentBackwards: return "stamp is earlier than the previous frame's";
    case FrameVerdict::DuplicateStamp: return "stamp equals the previous frame's";
  }
  return "?";
}

StateCov default_initial_covariance(ObservationKind kind) {
  const double pos = kind == ObservationKind::Cartesian ? 0.2 : 0.5;
  const double vel = kind == ObservationKind::Cartesian ? 1.0 : 1.5;
  return State(pos * pos, vel * vel, pos * pos, vel * vel).asDiagonal();
}

std::vector<TrackerConfig::Problem> TrackerConfig::problems() const {
  std::vector<Problem> out;
  if (filter == FilterKind::Kalman && observation.kind != ObservationKind::Cartesian)
    out.push_back({"filter", "the linear Kalman filter needs observation: cartesian (the polar model is non-linear)"});
  if (!(gate_probability > 0 && gate_probability < 1)) out.push_back({"gate_probability", "must be in (0, 1)"});
  if (birth_hits < 1) out.push_back({"birth_hits", "must be at least 1"});
  if (birth_max_gap < 1) out.push_back({"birth_max_gap", "must be at least 1 frame"});
  if (max_misses < 0) out.push_back({"max_misses", "must not be negative"});
  if (!(reach >= 0)) out.push_back({"reach", "must be >= 0 (0: the chi-square gate alone)"});
  if (!(reach_growth >= 0)) out.push_back({"reach_growth", "must be >= 0"});
  if (history_length < 1) out.push_back({"history_length", "must be at least 1"});
  if (!(process.sigma_x >= 0 && process.sigma_y >= 0)) out.push_back({"process_noise", "must be >= 0"});
  if (!(observation.R(0, 0) > 0 && observation.R(1, 1) > 0 && observation.R.determinant() > 0))
    out.push_back({observation.kind == ObservationKind::Polar ? "polar_noise" : "cartesian_noise",
                   "both standard deviations must be > 0"});
  const StateCov P0 = initial_covariance.isZero() ? default_initial_covariance(observation.kind) : initial_covariance;
  if (!(max_position_variance > P0(0, 0) + P0(2, 2)))
    out.push_back({"max_position_variance",
                   "must exceed a new track's position variance var_x + var_y (" + std::to_string(P0(0, 0) + P0(2, 2)) +
                       " m^2 with this observation model), or every track is deleted as soon as it is born"});
  if (!(sigma.alpha * sigma.alpha * (4 + sigma.kappa) > 0))
    out.push_back({"sigma_points", "alpha^2 (n + kappa) must be > 0 (n = 4)"});
  return out;
}

MultiTargetTracker::MultiTargetTracker(TrackerConfig config) : config_(std::move(config)) {
  if (auto problems = config_.problems(); !problems.empty()) {
    std::string all = "tracker configuration:";
    for (const auto& p : problems) all += " " + p.field + ": " + p.message + ";";
    throw std::invalid_argument(all);
  }
  weights_ = UnscentedWeights(config_.sigma);
  gate_ = chi_square_2dof_quantile(config_.gate_probability);
  initial_covariance_ = config_.initial_covariance.isZero() ? default_initial_covariance(config_.observation.kind)
                                                            : config_.initial_covariance;
}

std::optional<Track> MultiTargetTracker::end_track(std::int64_t id) {
  const auto it = std::find_if(tracks_.begin(), tracks_.end(), [&](const Track& t) { return t.id == id; });
  if (it == tracks_.end()) return std::nullopt;
  Track ended = std::move(*it);
  tracks_.erase(it);  // keeps the others oldest first
  ++counters_.ended_by_takeover, ++counters_.tracks_ended;
  return ended;
}

void MultiTargetTracker::reset() {
  tracks_.clear();
  birth_.clear();
  next_id_ = 1;
  has_stamp_ = false;
  last_stamp_ = 0;
  result_ = StepResult{};
}

MeasurementPrediction MultiTargetTracker::predict_measurement(const Track& t, const SensorPose2& pose) const {
  if (config_.filter == FilterKind::Kalman) return predict_measurement_linear(t.x, t.P, config_.observation);
  return predict_measurement_ukf(t.x, t.P, config_.observation, pose, weights_);
}

FrameVerdict MultiTargetTracker::check(const FrameInput& in) const {
  if (!std::isfinite(in.stamp)) return FrameVerdict::BadStamp;
  if (!finite_pose(in.pose)) return FrameVerdict::BadPose;
  if (has_stamp_ && in.stamp < last_stamp_) return FrameVerdict::TimeWentBackwards;
  // A repeated stamp is the same scan again (or a broken clock): updating with it would
  // count the same evidence twice at dt = 0 and shrink the covariance for nothing.
  if (has_stamp_ && in.stamp == last_stamp_) return FrameVerdict::DuplicateStamp;
  return FrameVerdict::Accepted;
}

const StepResult& MultiTargetTracker::step(const FrameInput& in) {
  double dt = 0;
  if (!accept_frame(in, dt)) return result_;
  gather_observations(in);
  predict_tracks(dt, in.pose);
  gate_and_associate();
  update_tracks(in);
  delete_lost_tracks();
  give_births(in);
  counters_.live_sum += tracks_.size();
  counters_.max_live = std::max<std::uint64_t>(counters_.max_live, tracks_.size());
  return result_;
}

// A frame that cannot be used (bad stamp or pose, time going back) changes nothing but the
// counters; a usable one advances the clock by dt.
bool MultiTargetTracker::accept_frame(const FrameInput& in, double& dt) {
  result_.ended.clear();
  result_.end_reasons.clear();
  result_.born = 0;
  result_.rejected_observations = 0;
  result_.verdict = check(in);
  if (result_.verdict != FrameVerdict::Accepted) {
    result_.rejected_observations = in.observations.size();
    ++counters_.rejected_frames;
    counters_.rejected_observations += in.observations.size();
    return false;
  }
  dt = has_stamp_ ? in.stamp - last_stamp_ : 0.0;
  has_stamp_ = true;
  last_stamp_ = in.stamp;
  ++frame_;
  ++counters_.frames;
  return true;
}

void MultiTargetTracker::gather_observations(const FrameInput& in) {
  valid_.clear();
  z_.clear();
  world_.clear();
  for (std::size_t j = 0; j < in.observations.size(); ++j) {
    const Observation& o = in.observations[j];
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) {
      ++result_.rejected_observations;
      continue;
    }
    valid_.push_back(int(j));
    world_.emplace_back(o.x, o.y);
    z_.push_back(config_.observation.measure(o.x, o.y, in.pose));
  }
  counters_.rejected_observations += result_.rejected_observations;
  counters_.observations += valid_.size();
}

// Predict, and what each track expects to see.
void MultiTargetTracker::predict_tracks(double dt, const SensorPose2& pose) {
  predicted_.resize(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    if (dt > 0) cv_predict(t.x, t.P, dt, config_.process);
    if (make_positive_definite(t.P)) ++counters_.covariance_repairs;
    ++t.age;
    predicted_[i] = predict_measurement(t, pose);
  }
}

// The cost of every gated pair, then one observation per track at most.
void MultiTargetTracker::gate_and_associate() {
  const std::size_t rows = tracks_.size(), cols = valid_.size();
  constexpr double kOutside = std::numeric_limits<double>::infinity();
  cost_.assign(rows * cols, kOutside);
  for (std::size_t i = 0; i < rows; ++i) {
    const MeasurementPrediction& m = predicted_[i];
    if (!m.valid) continue;
    const double reach2 = squared_reach_of(tracks_[i]);
    const bool bounded = reach2 < kOutside;  // reach off: the gate alone, no distance to take
    const Eigen::Vector2d at(tracks_[i].x(0), tracks_[i].x(2));
    for (std::size_t j = 0; j < cols; ++j) {
      if (bounded && (world_[j] - at).squaredNorm() > reach2) continue;
      const double d2 = m.distance2(config_.observation.residual(z_[j], m.z));
      if (d2 <= gate_) cost_[i * cols + j] = config_.correlation_log ? d2 + m.log_det_S : d2;
    }
  }
  associate(config_.association, solver_, cost_, rows, cols, assignment_);
}

// How far from its predicted position a track may find its next observation. The chi-square
// gate alone grows with the covariance of a track that coasts, until it holds the neighbours
// of a crowd; a person's centroid moves by a bounded amount however long it was unseen.
double MultiTargetTracker::squared_reach_of(const Track& t) const {
  if (!(config_.reach > 0)) return std::numeric_limits<double>::infinity();
  const double reach = config_.reach + config_.reach_growth * std::max(0.0, last_stamp_ - t.last_observed);
  return reach * reach;
}

// Update the chosen pairs; everything else coasts on its prediction.
void MultiTargetTracker::update_tracks(const FrameInput& in) {
  observation_used_.assign(valid_.size(), 0);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    const int j = assignment_[i];
    std::int32_t cluster = -1;
    if (j >= 0) {
      observation_used_[std::size_t(j)] = 1;
      const Measurement innovation = config_.observation.residual(z_[std::size_t(j)], predicted_[i].z);
      if (apply_update(t.x, t.P, predicted_[i], innovation, config_.filter, config_.observation))
        ++counters_.covariance_repairs;
      ++t.hits;
      t.misses = 0;
      t.last_observed = in.stamp;
      cluster = in.observations[std::size_t(valid_[std::size_t(j)])].cluster;
      ++counters_.matched;
    } else {
      ++t.misses;
    }
    t.history.push(sample_of(t.x, t.P, in.sequence, in.stamp, cluster));
  }
}

// Delete the lost: too uncertain, or unseen for too long.
void MultiTargetTracker::delete_lost_tracks() {
  survivors_.clear();
  for (Track& t : tracks_) {
    const bool too_uncertain = t.P(0, 0) + t.P(2, 2) > config_.max_position_variance;
    const bool unseen = config_.max_misses > 0 && t.misses >= std::uint32_t(config_.max_misses);
    if (too_uncertain || unseen) {
      result_.end_reasons.push_back(too_uncertain ? EndReason::Variance : EndReason::Misses);
      ++(too_uncertain ? counters_.ended_by_variance : counters_.ended_by_misses);
      result_.ended.push_back(std::move(t));
    } else {
      survivors_.push_back(std::move(t));
    }
  }
  tracks_.swap(survivors_);
  counters_.tracks_ended += result_.ended.size();
}

// Births from what no track took.
void MultiTargetTracker::give_births(const FrameInput& in) {
  unmatched_.clear();
  for (std::size_t j = 0; j < valid_.size(); ++j)
    if (!observation_used_[j]) unmatched_.push_back(valid_[j]);
  born_.clear();
  const BirthRules rules{config_.birth_hits, config_.birth_max_gap, gate_};
  birth_.step(frame_, in.stamp, in.observations, unmatched_, config_.observation, in.pose, rules,
              config_.association, solver_, born_);
  for (const Birth& b : born_) {
    Track t;
    t.id = next_id_++;
    t.x = b.x;
    t.P = initial_covariance_;
    t.hits = b.hits;
    t.last_observed = in.stamp;
    t.history = HistoryRing(config_.history_length);
    t.history.push(sample_of(t.x, t.P, in.sequence, in.stamp, b.cluster));
    tracks_.push_back(std::move(t));
  }
  result_.born = born_.size();
  counters_.tracks_born += born_.size();
}

}  // namespace pnlidar::tracking
