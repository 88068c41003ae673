// Step 3 of the refinement: pieces of one person become one cluster again.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cluster_refiner.h"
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
  join_keys_.clear();  // candidates by the low x of their box, as sortable keys
  for (std::size_t p = 0; p < n; ++p)
    if (candidate(parts_[p])) join_keys_.push_back((std::uint64_t(ordered_bits(parts_[p].lo[0])) << 32) | p);
  std::sort(join_keys_.begin(), join_keys_.end());
  order_.resize(join_keys_.size());
  for (std::size_t k = 0; k < join_keys_.size(); ++k) order_[k] = std::uint32_t(join_keys_[k]);
  const std::size_t candidates = order_.size();
  pairs_.clear();
  for (std::size_t i = 0; i < candidates; ++i) {
    const Part& a = parts_[order_[i]];
    for (std::size_t j = i + 1; j < candidates && parts_[order_[j]].lo[0] <= a.hi[0] + config_.join_gap; ++j) {
      const Part& b = parts_[order_[j]];
      float gap = 0;
      if (joinable(a, b, gap))
        pairs_.push_back({gap, std::min(order_[i], order_[j]), std::max(order_[i], order_[j])});
    }
  }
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
