#include "trajectory_rules.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pnlidar::trajectory_experts {

TrajectoryStats trajectory_stats(const EntryRing& ring, std::size_t first, std::size_t count) {
  TrajectoryStats s;
  s.first = first;
  s.entries = count;
  if (count == 0) return s;
  double speed = 0, variance = 0, mean_x = 0, mean_y = 0;
  for (std::size_t i = first; i < first + count; ++i) {
    const TrackEntry& e = ring[i];
    mean_x += e.x, mean_y += e.y;
    // The speed is the norm of the velocity (eq. 11), not the authors' |vx + vy|.
    speed += std::hypot(e.vx, e.vy);
    variance += e.variance();
    if (i > first) {
      const TrackEntry& before = ring[i - 1];
      const double step = std::hypot(e.x - before.x, e.y - before.y);
      s.path += step;
      s.max_step = std::max(s.max_step, step);
    }
  }
  mean_x /= double(count), mean_y /= double(count);
  for (std::size_t i = first; i < first + count; ++i)
    s.spread = std::max(s.spread, std::hypot(ring[i].x - mean_x, ring[i].y - mean_y));
  s.duration = ring[first + count - 1].stamp - ring[first].stamp;
  s.mean_speed = speed / double(count);
  s.mean_variance = variance / double(count);
  return s;
}

std::optional<std::string> PositiveRules::problem() const {
  if (min_speed > max_speed) return "min_speed exceeds max_speed: no speed is human-like";
  if (!(carry_time >= 0)) return "carry_time must be >= 0";
  if (!(max_height_change >= 0)) return "max_height_change must be >= 0";
  if (!(max_width_ratio == 0 || max_width_ratio >= 1)) return "max_width_ratio must be 0 (off) or >= 1";
  if (!(min_probability >= 0 && min_probability < 1)) return "min_probability must be in [0, 1)";
  if (!(escort_distance >= 0)) return "escort_distance must be >= 0";
  if (!(escort_height >= 0)) return "escort_height must be >= 0";
  if (!(max_median_width >= 0)) return "max_median_width must be >= 0";
  return std::nullopt;
}

std::optional<std::string> NegativeRules::problem() const {
  if (min_entries < 2) return "min_entries must be at least 2: a path needs two entries";
  if (!(still_radius >= 0)) return "still_radius must be >= 0";
  if (!(still_extent_margin >= 0)) return "still_extent_margin must be >= 0";
  if (still_lifetime > 0 && !(still_radius > 0) && !(still_extent_margin > 0))
    return "still_radius or still_extent_margin must be above 0 when still_lifetime is set";
  if (!(max_probability > 0 && max_probability <= 1)) return "max_probability must be in (0, 1]";
  return std::nullopt;
}

void TrackLife::add(const TrackEntry& e) {
  if (!started) born_stamp = e.stamp, born_x = e.x, born_y = e.y, started = true;
  last_stamp = e.stamp;
  farthest = std::max(farthest, std::hypot(e.x - born_x, e.y - born_y));
  if (!e.has_footprint) return;
  if (footprints++ == 0) {
    union_min_x = e.min_x, union_max_x = e.max_x, union_min_y = e.min_y, union_max_y = e.max_y;
  } else {
    union_min_x = std::min(union_min_x, e.min_x), union_max_x = std::max(union_max_x, e.max_x);
    union_min_y = std::min(union_min_y, e.min_y), union_max_y = std::max(union_max_y, e.max_y);
  }
  widest = std::max(widest, e.max_x - e.min_x);
  deepest = std::max(deepest, e.max_y - e.min_y);
}

double TrackLife::extent_growth() const {
  if (footprints == 0) return std::numeric_limits<double>::infinity();
  return std::max(union_max_x - union_min_x - widest, union_max_y - union_min_y - deepest);
}

namespace {

// The tests of the rule that do not depend on how long the track has been watched.
std::uint32_t stillness_failures(const TrackLife& life, const NegativeRules& rules) {
  std::uint32_t failures = 0;
  if (rules.still_radius > 0 && life.farthest > rules.still_radius) failures |= kMovedSinceBirth;
  // A micrometre of slack: extents are differences of floats.
  if (rules.still_extent_margin > 0 && life.extent_growth() > rules.still_extent_margin + 1e-6) failures |= kGrewSinceBirth;
  return failures;
}

}  // namespace

std::uint32_t still_since_birth_failures(const TrackLife& life, const NegativeRules& rules) {
  if (!(rules.still_lifetime > 0)) return 0;
  std::uint32_t failures = stillness_failures(life, rules);
  if (life.observed() < rules.still_lifetime) failures |= kTooYoung;
  return failures;
}

bool still_so_far(const TrackLife& life, const NegativeRules& rules) {
  const bool tested = rules.still_radius > 0 || rules.still_extent_margin > 0;
  return tested && stillness_failures(life, rules) == 0;
}

Verdict judge_positive(const EntryRing& ring, bool ever_human, const PositiveRules& rules) {
  Verdict v;
  if (ring.size() < 2) {
    v.failures = kTooShort;
    return v;
  }
  v.stats = trajectory_stats(ring, 0, ring.size());
  if (v.stats.duration < rules.min_duration) {
    v.failures = kTooShort;
    return v;
  }
  v.judged = true;
  const TrajectoryStats& s = v.stats;
  if (s.path < rules.min_path) v.failures |= kPath;
  if (s.mean_speed < rules.min_speed || s.mean_speed > rules.max_speed) v.failures |= kSpeed;
  if (s.mean_variance > rules.max_variance) v.failures |= kVariance;
  if (rules.require_human && !ever_human) v.failures |= kNeverHuman;
  v.accepted = v.failures == 0;
  return v;
}

Verdict judge_negative(const EntryRing& ring, const NegativeRules& rules) {
  Verdict v;
  // The shortest stretch of latest entries that is long enough, so that the path (which grows
  // with every jitter of the centroid) is always measured over about the same span.
  const std::size_t n = ring.size();
  std::size_t count = 0;
  for (std::size_t k = 2; k <= n; ++k) {
    const double span = ring[n - 1].stamp - ring[n - k].stamp;
    if (span >= rules.min_duration || k >= rules.min_entries) {
      count = k;
      break;
    }
  }
  if (count == 0) {
    v.failures = kTooShort;
    if (n > 0) v.stats = trajectory_stats(ring, 0, n);
    return v;
  }
  v.judged = true;
  v.stats = trajectory_stats(ring, n - count, count);
  const TrajectoryStats& s = v.stats;
  if ((rules.per_step ? s.max_step : s.path) > rules.max_path) v.failures |= kPath;
  if (s.mean_speed > rules.max_speed) v.failures |= kSpeed;
  if (s.mean_variance > rules.max_variance) v.failures |= kVariance;
  if (rules.max_spread > 0 && s.spread > rules.max_spread) v.failures |= kSpread;
  v.accepted = v.failures == 0;
  return v;
}

bool positive_sample(const TrackEntry& e, const PositiveRules& rules) {
  if (e.emitted) return false;
  if (rules.require_human && e.human) return false;  // already right: nothing to correct
  return !rules.per_cluster_variance || e.variance() <= rules.max_variance;
}

namespace {

// The median of one known (> 0) size of the ring's clusters; 0 when none is known.
double median_size(const EntryRing& ring, float TrackEntry::*size) {
  std::vector<float> known;
  known.reserve(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (ring[i].*size > 0) known.push_back(ring[i].*size);
  if (known.empty()) return 0;
  const auto mid = known.begin() + std::ptrdiff_t(known.size() / 2);
  std::nth_element(known.begin(), mid, known.end());
  return *mid;
}

}  // namespace

double median_height(const EntryRing& ring) { return median_size(ring, &TrackEntry::height); }

double median_width(const EntryRing& ring) { return median_size(ring, &TrackEntry::width); }

bool consistent_height(const TrackEntry& e, double median, const PositiveRules& rules) {
  if (rules.max_height_change <= 0 || median <= 0 || e.height <= 0) return true;
  return std::abs(double(e.height) - median) <= rules.max_height_change;
}

bool consistent_width(const TrackEntry& e, double median, const PositiveRules& rules) {
  if (rules.max_width_ratio <= 0 || median <= 0 || e.width <= 0) return true;
  const double w = e.width;
  return w <= rules.max_width_ratio * median && w * rules.max_width_ratio >= median;
}

bool negative_sample(const TrackEntry& e, const NegativeRules& rules) {
  return !e.emitted && (e.human || !rules.require_human);
}

// NaN (no model yet) compares false both ways: never held back.
bool contradicted(const TrackEntry& e, const PositiveRules& rules) { return e.probability < rules.min_probability; }
bool contradicted(const TrackEntry& e, const NegativeRules& rules) { return e.probability > rules.max_probability; }

bool keeps_beside(const EntryRing& track, double since, const EntryRing& other, double distance) {
  std::size_t own = 0, matched = 0, j = 0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const TrackEntry& e = track[i];
    if (e.stamp < since) continue;
    ++own;
    while (j < other.size() && other[j].sequence < e.sequence) ++j;
    if (j == other.size() || other[j].sequence != e.sequence) continue;
    if (std::hypot(e.x - other[j].x, e.y - other[j].y) > distance) return false;
    ++matched;
  }
  return matched >= 4 && 2 * matched >= own;
}

}  // namespace pnlidar::trajectory_experts
