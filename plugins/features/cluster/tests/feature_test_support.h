#pragma once

// Small clusters built by hand for the core's tests, and a one-call way to compute a row.

#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "pnlidar/features/cluster_features.h"

namespace pnlidar::features::testing {

struct P {
  float x, y, z, intensity;
};

inline std::vector<float> row_of(const FeatureSet& set, const std::vector<P>& points, const FeatureOptions& o = {}) {
  std::vector<std::uint32_t> members(points.size());
  std::iota(members.begin(), members.end(), 0u);
  std::vector<float> out(set.dimension());
  FeatureScratch scratch;
  compute(set, view_of(std::span<const P>(points)), members, out, scratch, o);
  return out;
}

// Feature fk of a full f1..f10 row.
inline std::vector<float> feature(const std::vector<float>& row, const FeatureSet& set, int k) {
  const auto from = row.begin() + set.offset(k);
  return {from, from + kFeatureDimension[std::size_t(k - 1)]};
}

inline std::vector<float> feature_of(int k, const std::vector<P>& points, const FeatureOptions& o = {}) {
  const FeatureSet all = FeatureSet::all();
  return feature(row_of(all, points, o), all, k);
}

inline float sum(const std::vector<float>& v) { return std::accumulate(v.begin(), v.end(), 0.0f); }

// The points turned by `angle` radians about the sensor's z axis (a change of bearing).
inline std::vector<P> turned(const std::vector<P>& points, double angle) {
  std::vector<P> out;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const P& p : points)
    out.push_back({float(c * p.x - s * p.y), float(s * p.x + c * p.y), p.z, p.intensity});
  return out;
}

// The 8 corners of a box with half-sizes (hx, hy, hz) centred at (cx, cy, cz).
inline std::vector<P> box_corners(float cx, float cy, float cz, float hx, float hy, float hz, float intensity = 50) {
  std::vector<P> out;
  for (int i : {-1, 1})
    for (int j : {-1, 1})
      for (int k : {-1, 1}) out.push_back({cx + float(i) * hx, cy + float(j) * hy, cz + float(k) * hz, intensity});
  return out;
}

}  // namespace pnlidar::features::testing
