#pragma once

// Hand-made tracks for the core tests: straight walks, still objects and swaying people,
// observed at 10 Hz.

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/entry_ring.h"

namespace pnlidar::trajectory_experts::testing {

constexpr double kDt = 0.1;  // s between scans

// Entry k of a target at (x0 + vx t, y0 + vy t), t = k dt, with the filter's velocity exact.
inline TrackEntry walking_entry(std::size_t k, double vx, double vy, double variance = 0.01, bool human = false) {
  TrackEntry e;
  e.sequence = k;
  e.stamp = double(k) * kDt;
  e.x = vx * e.stamp, e.y = vy * e.stamp;
  e.vx = vx, e.vy = vy;
  e.var_x = e.var_y = variance / 2;
  e.cluster = std::int32_t(k % 7);
  e.probability = human ? 0.9f : 0.1f;
  e.human = human;
  return e;
}

// A person standing at (5, 2) whose centroid moves `sway` m to one side and back, every scan.
inline TrackEntry swaying_entry(std::size_t k, double sway, bool human = true) {
  TrackEntry e = walking_entry(k, 0, 0, 0.004, human);
  e.x = 5 + (k % 2 ? sway : 0.0), e.y = 2;
  return e;
}

inline std::vector<float> row_of(std::size_t k) { return {float(k), float(2 * k)}; }

inline EntryRing ring_of(const std::vector<TrackEntry>& entries, std::size_t capacity = 1000) {
  EntryRing ring(capacity, 2);
  for (const TrackEntry& e : entries) ring.push(e, row_of(e.sequence));
  return ring;
}

inline std::vector<TrackEntry> walk(std::size_t frames, double vx, double vy, double variance = 0.01) {
  std::vector<TrackEntry> out;
  for (std::size_t k = 0; k < frames; ++k) out.push_back(walking_entry(k, vx, vy, variance));
  return out;
}

}  // namespace pnlidar::trajectory_experts::testing
