#include "pnlidar/trackers/estimators.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace pnlidar::tracking {

UnscentedWeights::UnscentedWeights(const SigmaPointParams& p) {
  const double n = kStateSize;
  lambda = p.alpha * p.alpha * (n + p.kappa) - n;
  if (!(n + lambda > 0) || !std::isfinite(lambda))
    throw std::invalid_argument("sigma points: alpha^2 (n + kappa) must be > 0 (n = 4), got alpha " +
                                std::to_string(p.alpha) + ", kappa " + std::to_string(p.kappa));
  spread = std::sqrt(n + lambda);
  mean0 = lambda / (n + lambda);
  cov0 = mean0 + (1 - p.alpha * p.alpha + p.beta);
  other = 1 / (2 * (n + lambda));
}

bool sigma_points(const State& x, const StateCov& P, const UnscentedWeights& w, SigmaPoints& out) {
  const Eigen::LLT<StateCov> llt(P);
  if (llt.info() != Eigen::Success) return false;
  const StateCov L = llt.matrixL();
  out[0] = x;
  for (int i = 0; i < kStateSize; ++i) {
    const State d = w.spread * L.col(i);
    out[std::size_t(1 + i)] = x + d;
    out[std::size_t(1 + kStateSize + i)] = x - d;
  }
  return true;
}

namespace {

// Completes a prediction from S and the state-measurement cross-covariance: S^-1, log|S|,
// the gain. Usable only when S is positive definite and everything is finite.
void finish(MeasurementPrediction& m, const Eigen::Matrix<double, 4, 2>& Pxz) {
  m.S = 0.5 * (m.S + m.S.transpose());
  const double det = m.S.determinant();
  if (!(det > 0) || !std::isfinite(det) || !(m.S(0, 0) > 0)) return;
  m.S_inv = m.S.inverse();
  m.log_det_S = std::log(det);
  m.K = Pxz * m.S_inv;
  m.valid = m.K.allFinite() && m.z.allFinite();
}

}  // namespace

MeasurementPrediction predict_measurement_ukf(const State& x, const StateCov& P, const ObservationModel& model,
                                              const SensorPose2& pose, const UnscentedWeights& w) {
  MeasurementPrediction m;
  SigmaPoints chi;
  if (!sigma_points(x, P, w, chi)) return m;
  std::array<Measurement, kSigmaPoints> Z;
  for (int i = 0; i < kSigmaPoints; ++i) Z[std::size_t(i)] = model.measure(chi[std::size_t(i)], pose);
  // The mean of the bearings is taken as residuals from the centre point's, so a spread of
  // sigma points across +-pi averages to a bearing next to them, not to their opposite.
  const Measurement& ref = Z[0];
  Measurement mean_residual = Measurement::Zero();
  for (int i = 1; i < kSigmaPoints; ++i) mean_residual += w.mean(i) * model.residual(Z[std::size_t(i)], ref);
  m.z = ref + mean_residual;
  if (model.kind == ObservationKind::Polar) m.z(0) = wrap_angle(m.z(0));

  MeasurementCov S = MeasurementCov::Zero();
  Eigen::Matrix<double, 4, 2> Pxz = Eigen::Matrix<double, 4, 2>::Zero();
  for (int i = 0; i < kSigmaPoints; ++i) {
    const Measurement dz = model.residual(Z[std::size_t(i)], m.z);
    const State dx = chi[std::size_t(i)] - x;
    S += w.cov(i) * dz * dz.transpose();
    Pxz += w.cov(i) * dx * dz.transpose();
  }
  m.S = S + model.R;
  finish(m, Pxz);
  return m;
}

MeasurementPrediction predict_measurement_linear(const State& x, const StateCov& P, const ObservationModel& model) {
  if (model.kind != ObservationKind::Cartesian)
    throw std::invalid_argument("the linear Kalman filter needs the Cartesian observation model");
  MeasurementPrediction m;
  m.z = {x(0), x(2)};
  // H P H^T and P H^T without forming H: H selects rows/columns 0 and 2.
  MeasurementCov HPHt;
  HPHt << P(0, 0), P(0, 2), P(2, 0), P(2, 2);
  Eigen::Matrix<double, 4, 2> PHt;
  PHt.col(0) = P.col(0);
  PHt.col(1) = P.col(2);
  m.S = HPHt + model.R;
  finish(m, PHt);
  return m;
}

bool apply_update(State& x, StateCov& P, const MeasurementPrediction& m, const Measurement& innovation,
                  FilterKind filter, const ObservationModel& model) {
  x += m.K * innovation;
  if (filter == FilterKind::Kalman) {
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = 1;
    H(1, 2) = 1;
    const StateCov A = StateCov::Identity() - m.K * H;
    P = A * P * A.transpose() + m.K * model.R * m.K.transpose();
  } else {
    P -= m.K * m.S * m.K.transpose();
  }
  return make_positive_definite(P);
}

bool make_positive_definite(StateCov& P) {
  P = 0.5 * (P + P.transpose());
  const Eigen::LLT<StateCov> llt(P);
  if (llt.info() == Eigen::Success && P.allFinite()) return false;
  if (!P.allFinite()) {
    P = StateCov::Identity();  // nothing left to repair: a wide prior, soon deleted by variance
    return true;
  }
  constexpr double kFloor = 1e-9;
  Eigen::SelfAdjointEigenSolver<StateCov> eig(P);
  const State values = eig.eigenvalues().cwiseMax(kFloor);
  P = eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
  P = 0.5 * (P + P.transpose());
  return true;
}

}  // namespace pnlidar::tracking
