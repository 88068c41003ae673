#pragma once

// Small helpers for the tracker tests: a configuration in which hand computation is easy,
// and one frame fed from a list of points.

#include <vector>

#include "pnlidar/trackers/multi_target_tracker.h"

namespace pnlidar::tracking::test {

// Kalman filter, Cartesian observations with sigma 0.1 m: the association and birth gates
// are then plain distances (9.21 on d^2 with S = P + R).
inline TrackerConfig cartesian_config() {
  TrackerConfig c;
  c.filter = FilterKind::Kalman;
  c.observation = ObservationModel::cartesian(0.1, 0.1);
  c.max_misses = 10;
  return c;
}

struct Feeder {
  MultiTargetTracker tracker;
  std::uint64_t sequence = 0;
  double stamp = 0;
  double dt = 0.1;
  SensorPose2 pose;
  std::vector<Observation> obs;

  explicit Feeder(TrackerConfig c) : tracker(std::move(c)) {}

  // One frame with these world points; cluster k is point k.
  const StepResult& frame(const std::vector<std::pair<double, double>>& points) {
    obs.clear();
    for (std::size_t k = 0; k < points.size(); ++k) obs.push_back({points[k].first, points[k].second, std::int32_t(k)});
    ++sequence;
    stamp += dt;
    return tracker.step({sequence, stamp, pose, obs});
  }

  const Track* find(std::int64_t id) const {
    for (const Track& t : tracker.tracks())
      if (t.id == id) return &t;
    return nullptr;
  }
};

}  // namespace pnlidar::tracking::test
