#pragma once

// A pose on the floor (x, y, heading) and the two operations odometry needs: chaining a motion
// onto a pose, and the motion between two poses. Header only.

#include <cmath>

#include "pnlidar/geometry/angles.h"

namespace pnlidar::geometry {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;  // m, m, rad
};

// `motion` expressed in `base`'s frame, applied after `base`.
inline Pose2 compose(const Pose2& base, const Pose2& motion) {
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  return {base.x + c * motion.x - s * motion.y, base.y + s * motion.x + c * motion.y,
          wrap_angle(base.yaw + motion.yaw)};
}

// The motion that takes `from` to `to`, in `from`'s frame: compose(from, between(from, to)) == to.
inline Pose2 between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.yaw), s = std::sin(from.yaw);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(to.yaw - from.yaw)};
}

inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline double turn(const Pose2& a, const Pose2& b) { return angle_between(a.yaw, b.yaw); }

}  // namespace pnlidar::geometry
