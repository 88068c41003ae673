#pragma once

// Plain values shared by the tracker's parts. No framework headers: the core is tested alone.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/LU>  // determinant() and inverse() of the 2x2 and 4x4 matrices

namespace pnlidar::tracking {

// State [x, vx, y, vy] in the fixed world frame (the order of the paper's eq. 4).
using State = Eigen::Matrix<double, 4, 1>;
using StateCov = Eigen::Matrix<double, 4, 4>;
using Measurement = Eigen::Vector2d;
using MeasurementCov = Eigen::Matrix2d;

enum class FilterKind { Ukf, Kalman };
enum class ObservationKind { Polar, Cartesian };
enum class AssociationKind { Hungarian, Greedy };

// Where the sensor was in the world when the scan was taken, on the floor plane.
struct SensorPose2 {
  double x = 0, y = 0, yaw = 0;
};

// One cluster's centroid, already in the world frame, and the cluster it came from.
struct Observation {
  double x = 0, y = 0;
  std::int32_t cluster = -1;
};

// One track at one frame: what the stage turns into a pnlidar::TrackPoint.
struct TrackSample {
  std::uint64_t sequence = 0;
  double stamp = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
  double var_x = 0, var_y = 0, cov_xy = 0;
  std::int32_t cluster = -1;  // the observation's cluster when one updated the track, else -1
};

inline TrackSample sample_of(const State& s, const StateCov& P, std::uint64_t sequence, double stamp,
                             std::int32_t cluster) {
  return {sequence, stamp, s(0), s(2), s(1), s(3), P(0, 0), P(2, 2), P(0, 2), cluster};
}

}  // namespace pnlidar::tracking
