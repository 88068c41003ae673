#pragma once

#include <vector>

#include "pnlidar/sim/scenario.hpp"

namespace pnlidar::sim::detail {

// Where something that has travelled a given distance along a waypoint path is, in closed
// form, so that any instant can be evaluated without simulating the ones before it.
class PathFollower {
 public:
  struct Sample {
    Vec2 position;
    Vec2 direction;  // unit direction of motion (zero when stopped)
    double heading = 0.0;  // radians, smoothed over corners
    bool stopped = false;  // Repeat::none after the last waypoint
  };

  PathFollower() = default;
  PathFollower(const std::vector<Vec2>& waypoints, Repeat repeat);

  bool empty() const { return points_.size() < 2; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

  // `distance` is the distance travelled since the start of the path (>= 0).
  Sample at(double distance) const;

 private:
  struct ArcPoint {
    Vec2 position;
    Vec2 tangent;  // along the polyline, in the direction of increasing arc length
  };
  ArcPoint point_at_arc(double arc) const;
  // Arc position and direction sign (+1 forward, -1 backward) for a travelled distance.
  double arc_for(double distance, double& sign, bool& stopped) const;

  std::vector<Vec2> points_;  // for Repeat::loop the first point is repeated at the end
  std::vector<double> cumulative_;
  Repeat repeat_ = Repeat::none;
};

}  // namespace pnlidar::sim::detail
