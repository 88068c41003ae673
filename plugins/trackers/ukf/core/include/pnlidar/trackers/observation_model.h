#pragma once

// What the sensor measures of a target on the floor: its bearing and range from the sensor
// (paper eq. 6), or its world (x, y). Both are taken relative to the sensor's real pose in
// the world at that scan; the authors' code put the sensor at the world origin instead.

#include <cmath>
#include <numbers>

#include "pnlidar/geometry/angles.h"
#include "pnlidar/trackers/tracking_types.h"

namespace pnlidar::tracking {

using geometry::wrap_angle;  // into (-pi, pi]

struct ObservationModel {
  ObservationKind kind = ObservationKind::Polar;
  // Polar: diag(sigma_bearing^2 [rad^2], sigma_range^2 [m^2]); Cartesian: diag(sx^2, sy^2) [m^2].
  MeasurementCov R = MeasurementCov::Identity() * 0.01;

  static ObservationModel polar(double sigma_bearing, double sigma_range) {
    ObservationModel m;
    m.kind = ObservationKind::Polar;
    m.R = Eigen::Vector2d(sigma_bearing * sigma_bearing, sigma_range * sigma_range).asDiagonal();
    return m;
  }
  static ObservationModel cartesian(double sigma_x, double sigma_y) {
    ObservationModel m;
    m.kind = ObservationKind::Cartesian;
    m.R = Eigen::Vector2d(sigma_x * sigma_x, sigma_y * sigma_y).asDiagonal();
    return m;
  }

  // The measurement of a world point (x, y) seen from `pose`.
  Measurement measure(double x, double y, const SensorPose2& pose) const {
    if (kind == ObservationKind::Cartesian) return {x, y};
    const double dx = x - pose.x, dy = y - pose.y;
    return {wrap_angle(std::atan2(dy, dx) - pose.yaw), std::hypot(dx, dy)};
  }
  Measurement measure(const State& s, const SensorPose2& pose) const { return measure(s(0), s(2), pose); }

  // a - b, with the bearing difference wrapped: two bearings either side of +-pi are close.
  Measurement residual(const Measurement& a, const Measurement& b) const {
    Measurement d = a - b;
    if (kind == ObservationKind::Polar) d(0) = wrap_angle(d(0));
    return d;
  }

  // The measurement noise of an observation at world point (x, y), expressed in world x/y:
  // R itself for the Cartesian model, J R J^T for the polar one (J = d(x, y)/d(bearing, range)).
  Eigen::Matrix2d world_covariance(double x, double y, const SensorPose2& pose) const {
    if (kind == ObservationKind::Cartesian) return R;
    const double dx = x - pose.x, dy = y - pose.y;
    const double r = std::hypot(dx, dy);
    const double c = r > 0 ? dx / r : 1.0, s = r > 0 ? dy / r : 0.0;
    Eigen::Matrix2d J;
    J << -r * s, c,
          r * c, s;
    return J * R * J.transpose();
  }
};

}  // namespace pnlidar::tracking
