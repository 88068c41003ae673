#include "crowd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "pnlidar/sim/rng.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr double kClearance = 0.5;      // metres between a generated path and any obstacle
constexpr double kSegmentStep = 0.2;    // spacing of the clearance checks along a segment
constexpr int kAttemptsPerPoint = 200;
constexpr int kAttemptsPerPath = 50;
constexpr Vec2 kChildHeights{1.0, 1.4};

bool clear_segment(const Obstacles& obstacles, Vec2 a, Vec2 b) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kSegmentStep)));
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    if (obstacles.clearance(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)) < kClearance) return false;
  }
  return true;
}

class CrowdSampler {
 public:
  CrowdSampler(const CrowdSpec& crowd, std::uint64_t seed, const Obstacles& obstacles)
      : crowd_(crowd), rng_(seed), obstacles_(obstacles) {}

  std::optional<Vec2> free_point() {
    for (int attempt = 0; attempt < kAttemptsPerPoint; ++attempt) {
      const Vec2 p{rng_.uniform(crowd_.area[0], crowd_.area[2]),
                   rng_.uniform(crowd_.area[1], crowd_.area[3])};
      if (obstacles_.clearance(p.x, p.y) >= kClearance) return p;
    }
    return std::nullopt;
  }

  std::optional<Vec2> next_waypoint(Vec2 from) {
    for (int attempt = 0; attempt < kAttemptsPerPoint; ++attempt) {
      const std::optional<Vec2> p = free_point();
      if (!p) return std::nullopt;
      // Short hops make people mill about; ask for a few metres per leg.
      if (std::hypot(p->x - from.x, p->y - from.y) < 3.0) continue;
      if (clear_segment(obstacles_, from, *p)) return p;
    }
    return std::nullopt;
  }

  std::vector<Vec2> path() {
    const bool closed = crowd_.repeat == Repeat::loop;
    for (int attempt = 0; attempt < kAttemptsPerPath; ++attempt) {
      std::vector<Vec2> points;
      const std::optional<Vec2> start = free_point();
      if (!start) break;
      points.push_back(*start);
      while (points.size() < static_cast<std::size_t>(crowd_.waypoints)) {
        const std::optional<Vec2> next = next_waypoint(points.back());
        if (!next) break;
        points.push_back(*next);
      }
      if (points.size() < static_cast<std::size_t>(crowd_.waypoints)) continue;
      if (closed && !clear_segment(obstacles_, points.back(), points.front())) continue;
      return points;
    }
    return {};
  }

  PersonKind kind() {
    const double total = crowd_.walker_weight + crowd_.child_weight + crowd_.trolley_pusher_weight +
                         crowd_.standing_weight;
    double pick = rng_.uniform() * total;
    if ((pick -= crowd_.walker_weight) < 0.0) return PersonKind::walker;
    if ((pick -= crowd_.child_weight) < 0.0) return PersonKind::child;
    if ((pick -= crowd_.trolley_pusher_weight) < 0.0) return PersonKind::trolley_pusher;
    return crowd_.standing_weight > 0.0 ? PersonKind::standing : PersonKind::walker;
  }

  SplitMix64& rng() { return rng_; }

 private:
  const CrowdSpec& crowd_;
  SplitMix64 rng_;
  const Obstacles& obstacles_;
};

double path_length(const std::vector<Vec2>& points, bool closed) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  }
  if (closed) length += std::hypot(points.front().x - points.back().x, points.front().y - points.back().y);
  return length;
}

}  // namespace

double Obstacles::clearance(double x, double y) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Primitive* primitive : primitives) {
    nearest = std::min(nearest, footprint_distance(*primitive, x, y));
  }
  for (const Vec2& disc : discs) {
    nearest = std::min(nearest, std::hypot(x - disc.x, y - disc.y) - disc_radius);
  }
  return nearest;
}

std::vector<PersonSpec> generate_crowd(const CrowdSpec& crowd, std::size_t crowd_index,
                                       std::uint64_t seed, const Obstacles& obstacles) {
  CrowdSampler sampler(crowd, seed, obstacles);
  SplitMix64& rng = sampler.rng();
  std::vector<PersonSpec> people;
  for (int i = 0; i < crowd.count; ++i) {
    PersonSpec person;
    person.kind = sampler.kind();
    const Vec2 heights = person.kind == PersonKind::child ? kChildHeights : crowd.height_range;
    person.height = rng.uniform(heights.x, heights.y);
    if (person.kind == PersonKind::standing) {
      const std::optional<Vec2> at = sampler.free_point();
      if (!at) {
        throw std::runtime_error("crowds[" + std::to_string(crowd_index) +
                                 "]: no free place in the area for a standing person");
      }
      person.at = *at;
      person.heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    } else {
      person.path.waypoints = sampler.path();
      if (person.path.waypoints.empty()) {
        throw std::runtime_error("crowds[" + std::to_string(crowd_index) +
                                 "]: cannot find obstacle-free paths in the area");
      }
      const double speed = rng.uniform(crowd.speed_range.x, crowd.speed_range.y);
      person.path.speed = person.kind == PersonKind::child ? std::max(0.3, 0.85 * speed) : speed;
      person.path.repeat = crowd.repeat;
      // Spread the crowd along its paths instead of starting everyone at a waypoint.
      person.path.start_offset =
          rng.uniform() * path_length(person.path.waypoints, crowd.repeat == Repeat::loop);
    }
    people.push_back(person);
  }
  return people;
}

}  // namespace pnlidar::sim::detail
