#pragma once

// A short history of timestamped robot poses (odometry or tf), asked for the pose at a scan's
// time: the nearest sample, or the latest one at or before it, within a tolerance.

#include <deque>
#include <optional>

namespace pnlidar::velodyne {

struct TimedPose {
  double stamp = 0;
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0;
};

class PoseTrack {
 public:
  enum class Match { Nearest, Before };

  PoseTrack(Match match, double tolerance_s) : match_(match), tolerance_(tolerance_s) {}

  // Poses may arrive slightly out of order; they are kept sorted by stamp.
  void add(const TimedPose& p);
  // True once a query at `t` cannot change any more: a pose at or after `t` is known, or the
  // input has moved `tolerance` past it (`now` is the latest time seen on any topic).
  bool settled(double t, double now) const;
  std::optional<TimedPose> at(double t) const;
  // Drops the poses no query at or after `t` can need.
  void forget_before(double t);
  bool empty() const { return poses_.empty(); }

 private:
  Match match_;
  double tolerance_;
  std::deque<TimedPose> poses_;
};

// The pose of a sensor mounted at `offset` (metres, in the robot's frame) on a robot at `base`.
TimedPose mounted(const TimedPose& base, double dx, double dy, double dz);

}  // namespace pnlidar::velodyne
