#pragma once

// Multi-target tracker on the floor plane (paper Sec. 4.2): a constant-velocity UKF (or
// linear Kalman filter) per person, global nearest neighbour association with chi-square
// gating (and, optionally, a reach in metres from the prediction), birth from consistent
// unmatched observations, deletion by position variance or by consecutive misses.
//
// One step() per scan, in this order: check the frame, predict every track to its stamp,
// predict each track's measurement, cost every gated (track, observation) pair, assign,
// update the chosen pairs, record one sample per track, delete, then give the unmatched
// observations to track birth.

#include <cstdint>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include "pnlidar/trackers/association.h"
#include "pnlidar/trackers/estimators.h"
#include "pnlidar/trackers/motion_model.h"
#include "pnlidar/trackers/track_birth.h"
#include "pnlidar/trackers/history_ring.h"

namespace pnlidar::tracking {

struct TrackerConfig {
  FilterKind filter = FilterKind::Ukf;
  ObservationModel observation = ObservationModel::polar(0.01, 0.1);
  AssociationKind association = AssociationKind::Hungarian;
  AccelerationNoise process;
  SigmaPointParams sigma;
  double gate_probability = 0.99;
  bool correlation_log = true;    // cost d^2 + ln|S| (the authors' CORRELATION_LOG) instead of d^2
  int birth_hits = 4;
  int birth_max_gap = 3;          // frames
  int max_misses = 20;            // consecutive frames without observation; 0: no limit
  double max_position_variance = 1.0;  // var_x + var_y, m^2
  // A track may only take an observation within reach + reach_growth * (seconds since it was
  // last observed) of its predicted position, in metres; reach 0: the chi-square gate alone.
  double reach = 0;
  double reach_growth = 0;  // m/s
  std::size_t history_length = 600;
  // Zero: the authors' P0 for the observation model (see default_initial_covariance).
  StateCov initial_covariance = StateCov::Zero();

  // Problems in the configuration (empty when it is usable). `field` is the stage
  // parameter the problem is about.
  struct Problem {
    std::string field, message;
  };
  std::vector<Problem> problems() const;
};

// The authors' initial covariance: diag(0.2^2, 1^2, 0.2^2, 1^2) with the Cartesian model,
// diag(0.5^2, 1.5^2, 0.5^2, 1.5^2) with the polar one (state order x, vx, y, vy).
StateCov default_initial_covariance(ObservationKind kind);

struct Track {
  std::int64_t id = 0;
  State x = State::Zero();
  StateCov P = StateCov::Identity();
  std::uint32_t age = 0;     // frames since birth
  std::uint32_t misses = 0;  // consecutive frames without an observation
  std::uint32_t hits = 0;    // observations so far, those of its birth included
  double last_observed = 0;  // stamp of its last observation (of its birth at first)
  HistoryRing history;
};

enum class FrameVerdict { Accepted, BadStamp, BadPose, TimeWentBackwards, DuplicateStamp };
const char* to_string(FrameVerdict v);

struct FrameInput {
  std::uint64_t sequence = 0;
  double stamp = 0;
  SensorPose2 pose;
  std::span<const Observation> observations;
};

enum class EndReason { Variance, Misses };

struct StepResult {
  FrameVerdict verdict = FrameVerdict::Accepted;
  std::size_t rejected_observations = 0;  // not finite; or all of them when the frame was rejected
  std::vector<Track> ended;               // deleted this frame, with their whole history
  std::vector<EndReason> end_reasons;     // one per ended track
  std::size_t born = 0;                   // the last `born` entries of tracks() are new
};

struct TrackerCounters {
  std::uint64_t frames = 0;  // accepted
  std::uint64_t rejected_frames = 0;
  std::uint64_t observations = 0;  // accepted observations
  std::uint64_t rejected_observations = 0;
  std::uint64_t matched = 0;
  std::uint64_t tracks_born = 0;
  std::uint64_t tracks_ended = 0;
  std::uint64_t ended_by_variance = 0;
  std::uint64_t ended_by_misses = 0;
  std::uint64_t ended_by_takeover = 0;  // end_track: another track took over
  std::uint64_t covariance_repairs = 0;
  std::uint64_t live_sum = 0;  // live tracks summed over accepted frames
  std::uint64_t max_live = 0;
};

class MultiTargetTracker {
 public:
  // Throws std::invalid_argument listing config.problems() when there are any.
  explicit MultiTargetTracker(TrackerConfig config);

  const StepResult& step(const FrameInput& in);
  // Live tracks after the last step, oldest first.
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerCounters& counters() const { return counters_; }
  const TrackerConfig& config() const { return config_; }
  double gate() const { return gate_; }
  std::size_t candidates() const { return birth_.candidates(); }
  // Deletes live track `id` now (another track took over what it followed) and returns it with
  // its history; nothing when there is no such track. Counted as ended_by_takeover.
  std::optional<Track> end_track(std::int64_t id);
  // Back to the start of a sequence: no tracks, no candidates, ids from 1, no last stamp.
  // The counters are kept (they describe the whole run).
  void reset();

 private:
  MeasurementPrediction predict_measurement(const Track& t, const SensorPose2& pose) const;
  FrameVerdict check(const FrameInput& in) const;
  // The steps of step(), in order.
  bool accept_frame(const FrameInput& in, double& dt);
  void gather_observations(const FrameInput& in);
  void predict_tracks(double dt, const SensorPose2& pose);
  void gate_and_associate();
  double squared_reach_of(const Track& t) const;
  void update_tracks(const FrameInput& in);
  void delete_lost_tracks();
  void give_births(const FrameInput& in);

  TrackerConfig config_;
  UnscentedWeights weights_;
  double gate_ = 0;
  StateCov initial_covariance_;

  std::vector<Track> tracks_;
  std::vector<Track> survivors_;
  TrackBirth birth_;
  assignment::AssignmentSolver solver_;
  std::int64_t next_id_ = 1;
  bool has_stamp_ = false;
  double last_stamp_ = 0;
  std::uint64_t frame_ = 0;
  StepResult result_;
  TrackerCounters counters_;

  // Per-frame scratch, reused.
  std::vector<int> valid_;             // indices of the finite observations
  std::vector<Measurement> z_;         // their measurements
  std::vector<Eigen::Vector2d> world_; // their world positions
  std::vector<MeasurementPrediction> predicted_;
  std::vector<double> cost_;
  std::vector<int> assignment_;
  std::vector<char> observation_used_;
  std::vector<int> unmatched_;
  std::vector<Birth> born_;
};

}  // namespace pnlidar::tracking
