// f8 and f10: the cluster cut into 10 slices of equal height.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cluster_frame.h"

namespace pnlidar::features::detail {

namespace {

// Length and width of one slice: its extents along its own horizontal principal axes (major,
// then minor). Fewer than 2 points have no extent: 0, 0.
void slice_extent(const ClusterFrame& c, std::span<const std::uint32_t> at, float* out) {
  out[0] = out[1] = 0.0f;
  if (at.size() < 2) return;
  double mx = 0, my = 0;
  for (std::uint32_t k : at) mx += c.xr[k], my += c.yr[k];
  mx /= double(at.size()), my /= double(at.size());
  double a = 0, b = 0, d = 0;
  for (std::uint32_t k : at) {
    const double x = c.xr[k] - mx, y = c.yr[k] - my;
    a += x * x, b += x * y, d += y * y;
  }
  const Axis2 u = major_axis(a, b, d);
  double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_v = lo_u, hi_v = hi_u;
  for (std::uint32_t k : at) {
    const double x = c.xr[k], y = c.yr[k];
    const double pu = x * u.x + y * u.y, pv = y * u.x - x * u.y;
    lo_u = std::min(lo_u, pu), hi_u = std::max(hi_u, pu);
    lo_v = std::min(lo_v, pv), hi_v = std::max(hi_v, pv);
  }
  out[0] = float(hi_u - lo_u);
  out[1] = float(hi_v - lo_v);
}

}  // namespace

void slice_features(const ClusterFrame& c, const PointView& points, std::span<const std::uint32_t> members,
                    std::span<float> slices, std::span<float> slice_distance, FeatureScratch& scratch) {
  // Slice j holds the points with z in [z_min + j h/10, z_min + (j+1) h/10), the top one
  // also z_max; a cluster of no height is one slice, the first. Group the members by slice
  // (a counting sort of their positions) so each slice is a contiguous run.
  const double height = c.zr_max - c.zr_min;
  std::array<std::uint32_t, kSlices + 1> start{};
  for (std::size_t k = 0; k < c.n; ++k) ++start[std::size_t(bin_of(c.zr[k] - c.zr_min, height, kSlices)) + 1];
  for (int j = 0; j < kSlices; ++j) start[std::size_t(j + 1)] += start[std::size_t(j)];
  std::array<std::uint32_t, kSlices> fill{};
  std::copy_n(start.begin(), kSlices, fill.begin());
  scratch.by_slice.resize(c.n);
  for (std::size_t k = 0; k < c.n; ++k)
    scratch.by_slice[fill[std::size_t(bin_of(c.zr[k] - c.zr_min, height, kSlices))]++] = std::uint32_t(k);

  for (int j = 0; j < kSlices; ++j) {
    const std::span<const std::uint32_t> at(scratch.by_slice.data() + start[std::size_t(j)],
                                            start[std::size_t(j + 1)] - start[std::size_t(j)]);
    if (!slices.empty()) slice_extent(c, at, slices.data() + 2 * j);
    if (slice_distance.empty()) continue;
    // Eq. (8): the Euclidean norm of the slice's centroid in the sensor frame; empty: 0.
    if (at.empty()) {
      slice_distance[std::size_t(j)] = 0.0f;
      continue;
    }
    double sx = 0, sy = 0, sz = 0;
    for (std::uint32_t k : at) {
      const std::uint32_t i = members[k];
      sx += points.x(i), sy += points.y(i), sz += points.z(i);
    }
    const double m = double(at.size());
    slice_distance[std::size_t(j)] = float(std::sqrt((sx / m) * (sx / m) + (sy / m) * (sy / m) + (sz / m) * (sz / m)));
  }
}

}  // namespace pnlidar::features::detail
