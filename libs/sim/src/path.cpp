#include "path.hpp"

#include <algorithm>
#include <cmath>

namespace pnlidar::sim::detail {
namespace {

// Half-width of the window over which the heading is averaged: people and robots round
// their corners instead of snapping to the next segment's direction.
constexpr double kHeadingWindow = 0.3;

double positive_fmod(double value, double period) {
  const double r = std::fmod(value, period);
  return r < 0.0 ? r + period : r;
}

}  // namespace

PathFollower::PathFollower(const std::vector<Vec2>& waypoints, Repeat repeat)
    : points_(waypoints), repeat_(repeat) {
  if (repeat_ == Repeat::loop && points_.size() >= 2) points_.push_back(points_.front());
  cumulative_.reserve(points_.size());
  double total = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) total += std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y);
    cumulative_.push_back(total);
  }
  if (length() <= 0.0) points_.resize(std::min<std::size_t>(points_.size(), 1));
}

PathFollower::ArcPoint PathFollower::point_at_arc(double arc) const {
  const auto upper = std::upper_bound(cumulative_.begin(), cumulative_.end(), arc);
  std::size_t segment = static_cast<std::size_t>(upper - cumulative_.begin());
  segment = std::clamp<std::size_t>(segment, 1, points_.size() - 1);
  const Vec2& a = points_[segment - 1];
  const Vec2& b = points_[segment];
  const double segment_length = cumulative_[segment] - cumulative_[segment - 1];
  ArcPoint result;
  if (segment_length <= 0.0) {
    result.position = a;
    return result;
  }
  const double s = std::clamp((arc - cumulative_[segment - 1]) / segment_length, 0.0, 1.0);
  result.position = {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
  result.tangent = {(b.x - a.x) / segment_length, (b.y - a.y) / segment_length};
  return result;
}

double PathFollower::arc_for(double distance, double& sign, bool& stopped) const {
  const double total = length();
  sign = 1.0;
  stopped = false;
  switch (repeat_) {
    case Repeat::none:
      if (distance >= total) {
        stopped = true;
        return total;
      }
      return std::max(distance, 0.0);
    case Repeat::loop:
    case Repeat::restart: return positive_fmod(distance, total);
    case Repeat::pingpong: {
      const double folded = positive_fmod(distance, 2.0 * total);
      if (folded <= total) return folded;
      sign = -1.0;
      return 2.0 * total - folded;
    }
  }
  return 0.0;
}

PathFollower::Sample PathFollower::at(double distance) const {
  Sample sample;
  if (points_.empty()) return sample;
  if (empty()) {
    sample.position = points_.front();
    sample.stopped = true;
    return sample;
  }
  double sign = 1.0;
  const double arc = arc_for(distance, sign, sample.stopped);
  const ArcPoint here = point_at_arc(arc);
  sample.position = here.position;
  const Vec2 forward{here.tangent.x * sign, here.tangent.y * sign};
  if (!sample.stopped) sample.direction = forward;

  // Smoothed heading: the chord between the points a little behind and a little ahead,
  // both taken on the current lap so that a restart does not swing the heading around.
  double behind = distance - kHeadingWindow;
  double ahead = distance + kHeadingWindow;
  if (repeat_ == Repeat::restart) {
    const double lap_start = std::floor(distance / length()) * length();
    behind = std::max(behind, lap_start);
    ahead = std::min(ahead, lap_start + length() * (1.0 - 1e-9));
  }
  double unused_sign = 1.0;
  bool unused_stopped = false;
  const Vec2 a = point_at_arc(arc_for(behind, unused_sign, unused_stopped)).position;
  const Vec2 b = point_at_arc(arc_for(ahead, unused_sign, unused_stopped)).position;
  const double chord_x = b.x - a.x;
  const double chord_y = b.y - a.y;
  if (std::hypot(chord_x, chord_y) > 0.25 * kHeadingWindow) {
    sample.heading = std::atan2(chord_y, chord_x);
  } else {
    sample.heading = std::atan2(forward.y, forward.x);
  }
  return sample;
}

}  // namespace pnlidar::sim::detail
