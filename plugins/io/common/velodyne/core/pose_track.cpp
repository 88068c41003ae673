#include "pnlidar/velodyne/pose_track.hpp"

#include <algorithm>
#include <cmath>

namespace pnlidar::velodyne {

void PoseTrack::add(const TimedPose& p) {
  auto it = std::upper_bound(poses_.begin(), poses_.end(), p.stamp,
                             [](double t, const TimedPose& q) { return t < q.stamp; });
  poses_.insert(it, p);
}

bool PoseTrack::settled(double t, double now) const {
  return (!poses_.empty() && poses_.back().stamp >= t) || now > t + tolerance_;
}

std::optional<TimedPose> PoseTrack::at(double t) const {
  auto after = std::lower_bound(poses_.begin(), poses_.end(), t,
                                [](const TimedPose& q, double v) { return q.stamp < v; });
  const TimedPose* best = nullptr;
  if (after != poses_.end() && after->stamp == t) best = &*after;
  if (!best && after != poses_.begin()) best = &*std::prev(after);
  if (match_ == Match::Nearest && after != poses_.end() &&
      (!best || std::abs(after->stamp - t) < std::abs(best->stamp - t)))
    best = &*after;
  if (!best || std::abs(best->stamp - t) > tolerance_) return std::nullopt;
  return *best;
}

void PoseTrack::forget_before(double t) {
  // Keep the last pose before t: it may still be the nearest or the latest-before.
  while (poses_.size() > 1 && poses_[1].stamp <= t - tolerance_) poses_.pop_front();
}

TimedPose mounted(const TimedPose& b, double dx, double dy, double dz) {
  const double cr = std::cos(b.roll), sr = std::sin(b.roll), cp = std::cos(b.pitch), sp = std::sin(b.pitch),
               cy = std::cos(b.yaw), sy = std::sin(b.yaw);
  // R = Rz(yaw) Ry(pitch) Rx(roll), applied to the offset.
  TimedPose s = b;
  s.x += cy * cp * dx + (cy * sp * sr - sy * cr) * dy + (cy * sp * cr + sy * sr) * dz;
  s.y += sy * cp * dx + (sy * sp * sr + cy * cr) * dy + (sy * sp * cr - cy * sr) * dz;
  s.z += -sp * dx + cp * sr * dy + cp * cr * dz;
  return s;
}

}  // namespace pnlidar::velodyne
