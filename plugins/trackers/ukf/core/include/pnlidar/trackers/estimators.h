#pragma once

// The two filters' update steps: the unscented Kalman filter (any observation model) and
// the linear Kalman filter (Cartesian model only). Prediction is shared (motion_model.h).
//
// An update is split in two so that association can look at every (track, observation)
// pair cheaply: predict_measurement() runs once per track and frame and gives the expected
// measurement, the innovation covariance S and the gain K; a pair then costs one 2x2
// quadratic form, and apply_update() corrects the state of the pairs that were chosen.

#include <array>

#include "pnlidar/trackers/observation_model.h"

namespace pnlidar::tracking {

// Scaled unscented transform parameters (Julier 2002; Wan & van der Merwe 2000):
// lambda = alpha^2 (n + kappa) - n, sigma points at x +- sqrt((n + lambda) P) columns.
// The defaults (1, 2, 0) give lambda = 0: every weight is non-negative, so the predicted
// covariances are sums of outer products with positive weights, positive semi-definite by
// construction. The authors' kappa = 3 - n = -1 matches the fourth moment of a Gaussian
// but makes the centre weight negative, which can break positive definiteness.
struct SigmaPointParams {
  double alpha = 1.0;
  double beta = 2.0;
  double kappa = 0.0;
};

constexpr int kStateSize = 4;
constexpr int kSigmaPoints = 2 * kStateSize + 1;
using SigmaPoints = std::array<State, kSigmaPoints>;

struct UnscentedWeights {
  double lambda = 0;
  double spread = 0;  // sqrt(n + lambda)
  double mean0 = 0, cov0 = 0, other = 0;

  UnscentedWeights() : UnscentedWeights(SigmaPointParams{}) {}
  explicit UnscentedWeights(const SigmaPointParams& p);
  double mean(int i) const { return i == 0 ? mean0 : other; }
  double cov(int i) const { return i == 0 ? cov0 : other; }
};

// The 2n + 1 sigma points of N(x, P). False when P has no Cholesky factor.
bool sigma_points(const State& x, const StateCov& P, const UnscentedWeights& w, SigmaPoints& out);

// What an observation of one track is expected to be at this frame.
struct MeasurementPrediction {
  Measurement z = Measurement::Zero();  // expected measurement
  MeasurementCov S = MeasurementCov::Identity();      // innovation covariance, R included
  MeasurementCov S_inv = MeasurementCov::Identity();
  double log_det_S = 0;
  Eigen::Matrix<double, 4, 2> K = Eigen::Matrix<double, 4, 2>::Zero();  // gain
  bool valid = false;  // false: S was not positive definite; the track takes no observation

  // Squared Mahalanobis distance of an innovation.
  double distance2(const Measurement& innovation) const { return innovation.dot(S_inv * innovation); }
};

MeasurementPrediction predict_measurement_ukf(const State& x, const StateCov& P, const ObservationModel& model,
                                              const SensorPose2& pose, const UnscentedWeights& w);
// Linear Kalman filter: the model must be Cartesian (H picks x and y).
MeasurementPrediction predict_measurement_linear(const State& x, const StateCov& P, const ObservationModel& model);

// Corrects (x, P) with the innovation z - z_expected. The UKF form P - K S K^T and the Joseph
// form of the linear filter are equal in exact arithmetic; the Joseph form stays symmetric
// positive definite under rounding. Returns true when P had to be repaired afterwards.
bool apply_update(State& x, StateCov& P, const MeasurementPrediction& m, const Measurement& innovation,
                  FilterKind filter, const ObservationModel& model);

// Makes P symmetric and, when it has lost positive definiteness (rounding, a degenerate
// update), raises its eigenvalues to a small floor. Returns true when it had to do the latter.
bool make_positive_definite(StateCov& P);

}  // namespace pnlidar::tracking
