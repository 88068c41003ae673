#pragma once

// Constant-velocity prediction (paper eq. 4) with white-acceleration noise (eq. 7).

#include "pnlidar/trackers/tracking_types.h"

namespace pnlidar::tracking {

// Standard deviations of the unknown acceleration, m/s^2, along world x and y.
struct AccelerationNoise {
  double sigma_x = 1.4;
  double sigma_y = 1.4;
};

inline StateCov cv_transition(double dt) {
  StateCov F = StateCov::Identity();
  F(0, 1) = dt;
  F(2, 3) = dt;
  return F;
}

// Q = G diag(sx^2, sy^2) G^T with G = [[dt^2/2, 0], [dt, 0], [0, dt^2/2], [0, dt]]: eq. 7.
inline StateCov cv_process_noise(double dt, const AccelerationNoise& q) {
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt2 * dt2;
  const double qx = q.sigma_x * q.sigma_x, qy = q.sigma_y * q.sigma_y;
  StateCov Q = StateCov::Zero();
  Q(0, 0) = dt4 / 4 * qx;
  Q(0, 1) = Q(1, 0) = dt3 / 2 * qx;
  Q(1, 1) = dt2 * qx;
  Q(2, 2) = dt4 / 4 * qy;
  Q(2, 3) = Q(3, 2) = dt3 / 2 * qy;
  Q(3, 3) = dt2 * qy;
  return Q;
}

// The motion model is linear, so the unscented transform of it is exactly F P F^T + Q (a
// test shows the sigma points agree); both filters predict with this closed form.
inline void cv_predict(State& x, StateCov& P, double dt, const AccelerationNoise& q) {
  const StateCov F = cv_transition(dt);
  x = F * x;
  P = F * P * F.transpose() + cv_process_noise(dt, q);
  P = 0.5 * (P + P.transpose());
}

}  // namespace pnlidar::tracking
