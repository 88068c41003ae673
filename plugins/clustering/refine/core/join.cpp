// Step 3 of the refinement: pieces of one person become one cluster again.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pnlidar/clustering/cluster_refiner.h"
#include "sortable.h"

namespace pnlidar::refine {

namespace {
float axis_gap(const float* alo, const float* ahi, const float* blo, const float* bhi, int a) {
  return std::max(0.0f, std::max(blo[a] - ahi[a], alo[a] - bhi[a]));
}
float centre_range(const float* lo, const float* hi) {
  const float x = 0.5f * (lo[0] + hi[0]), y = 0.5f * (lo[1] + hi[1]);
  return std::sqrt(x * x + y * y);
}
}  // namespace

// Close enough to be pieces of one object: boxes within join_gap horizontally, and within
// the vertical gap that two missing rings leave at this range (torso over legs); and not a
// flat patch of floor at the other's feet.
bool ClusterRefiner::joinable(const Part& a, const Part& b, float& gap) const {
  // A flat piece at the other's feet is floor the ground filter left, not a piece of it.
  auto floor_under = [&](const Part& flat, const Part& other) {
    return flat.hi[2] - flat.lo[2] < config_.residue_height && flat.hi[2] < other.lo[2] + config_.residue_height;
  };
  if (floor_under(a, b) || floor_under(b, a)) return false;
  const float gx = axis_gap(a.lo, a.hi, b.lo, b.hi, 0), gy = axis_gap(a.lo, a.hi, b.lo, b.hi, 1);
  const float horizontal = std::sqrt(gx * gx + gy * gy);
  if (horizontal > config_.join_gap) return false;
  const float vertical = axis_gap(a.lo, a.hi, b.lo, b.hi, 2);
  const float range = std::min(centre_range(a.lo, a.hi), centre_range(b.lo, b.hi));
  if (vertical > std::max(config_.join_min_vertical_gap, 2.0f * range * ring_slope_)) return false;
  gap = horizontal + vertical;
  return true;
}

namespace {
// A bucket of the join grid: the two cell coordinates, offset to be unsigned, in one key.
std::uint64_t bucket_key(float x, float y, float cell) {
  auto coordinate = [cell](float v) {
    return std::uint64_t(std::clamp(std::floor(v / cell) + 32768.0f, 0.0f, 65535.0f));
  };
  return (coordinate(x) << 16) | coordinate(y);
}
}  // namespace

// Every joinable pair of candidates. They are bucketed by the low corner of their boxes in
// cells of join_max_width + join_gap: two boxes at most that wide and at most join_gap apart
// have low corners in the same or neighbouring cells. So each candidate is tested against its
// own bucket and four of its neighbours (the other four test it), whatever the scene: a field
// of thousands of small clusters costs what they cost, not their square.
template <class IsCandidate>
void ClusterRefiner::collect_join_pairs(const IsCandidate& candidate) {
  const float cell = config_.join_max_width + config_.join_gap;
  join_keys_.clear();  // (bucket << 32) | part, sorted: each bucket's parts are one run
  for (std::size_t p = 0; p < parts_.size(); ++p)
    if (candidate(parts_[p])) join_keys_.push_back((bucket_key(parts_[p].lo[0], parts_[p].lo[1], cell) << 32) | p);
  std::sort(join_keys_.begin(), join_keys_.end());
  pairs_.clear();
  auto test = [&](std::uint32_t a, std::uint32_t b) {
    float gap = 0;
    if (joinable(parts_[a], parts_[b], gap)) pairs_.push_back({gap, std::min(a, b), std::max(a, b)});
  };
  // The neighbours after a bucket in key order: (0, +1), (+1, -1), (+1, 0), (+1, +1). The
  // buckets rise with i, so each neighbour's run is found by a cursor that only moves forward:
  // one pass over the keys per neighbour, not a search per candidate.
  constexpr std::uint64_t kForward[4] = {1, (1 << 16) - 1, 1 << 16, (1 << 16) + 1};
  const std::size_t n = join_keys_.size();
  std::size_t cursor[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t bucket = join_keys_[i] >> 32;
    const std::uint32_t a = std::uint32_t(join_keys_[i]);
    for (std::size_t j = i + 1; j < n && (join_keys_[j] >> 32) == bucket; ++j) test(a, std::uint32_t(join_keys_[j]));
    for (int s = 0; s < 4; ++s) {
      const std::uint64_t next = bucket + kForward[s];
      std::size_t& c = cursor[s];
      while (c < n && (join_keys_[c] >> 32) < next) ++c;
      for (std::size_t j = c; j < n && (join_keys_[j] >> 32) == next; ++j) test(a, std::uint32_t(join_keys_[j]));
    }
  }
}

// Greedy, closest pairs first: two groups join when the box of their union still fits a
// person. Residue parts never join anything.
void ClusterRefiner::join_parts() {
  const std::size_t n = parts_.size();
  group_.resize(n);
  group_box_ = parts_;
  for (std::size_t p = 0; p < n; ++p) group_[p] = std::int32_t(p);
  // A part that alone does not fit a person (a wall, a row of seats) cannot be in a union
  // that does, so it is no candidate; this also keeps the sweep short beside long parts.
  auto candidate = [&](const Part& p) {
    return !p.residue && !p.too_wide && p.hi[0] - p.lo[0] <= config_.join_max_width && p.hi[1] - p.lo[1] <= config_.join_max_width &&
           p.hi[2] - p.lo[2] <= config_.join_max_height;
  };
  collect_join_pairs(candidate);
  std::sort(pairs_.begin(), pairs_.end(), [](const JoinPair& x, const JoinPair& y) {
    return x.gap < y.gap || (x.gap == y.gap && (x.a < y.a || (x.a == y.a && x.b < y.b)));
  });
  auto root = [&](std::uint32_t p) {
    while (group_[p] != std::int32_t(p)) p = std::uint32_t(group_[p]);
    return p;
  };
  for (const JoinPair& pair : pairs_) {
    const std::uint32_t ra = root(pair.a), rb = root(pair.b);
    if (ra == rb) continue;
    Part u = group_box_[ra];
    for (int a = 0; a < 3; ++a) u.lo[a] = std::min(u.lo[a], group_box_[rb].lo[a]), u.hi[a] = std::max(u.hi[a], group_box_[rb].hi[a]);
    if (u.hi[0] - u.lo[0] > config_.join_max_width || u.hi[1] - u.lo[1] > config_.join_max_width ||
        u.hi[2] - u.lo[2] > config_.join_max_height)
      continue;
    const std::uint32_t keep = std::min(ra, rb), gone = std::max(ra, rb);
    group_[gone] = std::int32_t(keep);
    group_box_[keep] = u;
    ++stats_.joins;
  }
}

}  // namespace pnlidar::refine
