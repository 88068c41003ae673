#pragma once

// Shared vocabulary of the clustering cores (framework-free, no PCL): a strided view of xyz
// points, a flat cluster list in canonical order, size limits, and the distance rule that
// both the fast implementation and the PCL reference apply bit for bit.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace pnlidar::clustering {

// Points as floats x, y, z at the start of every `stride` floats (pnlidar::Point: 6, KITTI
// x y z r: 4, plain xyz: 3). Every coordinate must be finite.
struct CloudView {
  const float* data = nullptr;
  std::size_t size = 0;
  std::size_t stride = 3;

  float x(std::size_t i) const { return data[i * stride]; }
  float y(std::size_t i) const { return data[i * stride + 1]; }
  float z(std::size_t i) const { return data[i * stride + 2]; }
};

// Clusters of point indices, stored flat: cluster k is indices[offsets[k], offsets[k+1]).
// Canonical order: members ascending, clusters by their smallest member.
struct Clusters {
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> offsets{0};

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> members(std::size_t k) const {
    return {indices.data() + offsets[k], offsets[k + 1] - offsets[k]};
  }
  void clear() {
    indices.clear();
    offsets.assign(1, 0);
  }
  bool operator==(const Clusters&) const = default;
};

// Clusters with fewer than min_points or more than max_points members are dropped.
struct SizeLimits {
  std::size_t min_points = 1;
  std::size_t max_points = std::numeric_limits<std::size_t>::max();
  bool accepts(std::size_t n) const { return n >= min_points && n <= max_points; }
};

// The squared radius PCL 1.13 compares against for a cluster tolerance `t`:
// EuclideanClusterExtraction::extract() casts the tolerance to float, and
// KdTreeFLANN::radiusSearch() squares it in double and casts the square to float.
inline float squared_threshold(double tolerance) {
  const double t = static_cast<float>(tolerance);
  return static_cast<float>(t * t);
}

// The squared distance exactly as FLANN's L2_Simple<float> computes it: float differences,
// float products, summed left to right. (The library that uses it is compiled with
// -ffp-contract=off, so no fused multiply-add changes a bit.)
inline float squared_distance(float ax, float ay, float az, float bx, float by, float bz) {
  const float dx = ax - bx, dy = ay - by, dz = az - bz;
  float d = dx * dx;
  d += dy * dy;
  d += dz * dz;
  return d;
}

// Two points are neighbours when squared_distance < squared_threshold: strictly less, as
// FLANN's radius search (KDTreeSingleIndex leaf test and RadiusResultSet::addPoint both use
// `dist < radius`). Points exactly at the tolerance are not neighbours.
inline bool neighbours(float d2, float threshold) { return d2 < threshold; }

}  // namespace pnlidar::clustering
