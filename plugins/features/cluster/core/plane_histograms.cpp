// f6 and f7: normalised 2-D histograms of the cluster on its two vertical principal planes.

#include <algorithm>
#include <array>
#include <limits>

#include "cluster_frame.h"

namespace pnlidar::features::detail {

namespace {

// Fractions of points per cell, rows (vertical bins, z from the bottom) outer, columns
// (horizontal bins, from the axis' negative end) inner. Both axes span the cluster's own
// extent.
template <int Rows, int Cols>
void histogram(const ClusterFrame& c, std::span<const double> horizontal, std::span<float> out) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double h : horizontal) lo = std::min(lo, h), hi = std::max(hi, h);
  std::array<std::uint32_t, Rows * Cols> counts{};
  const double width = hi - lo, height = c.zr_max - c.zr_min;
  for (std::size_t i = 0; i < c.n; ++i) {
    const int row = bin_of(c.zr[i] - c.zr_min, height, Rows);
    const int col = bin_of(horizontal[i] - lo, width, Cols);
    ++counts[std::size_t(row * Cols + col)];
  }
  const double n = double(c.n);
  for (std::size_t k = 0; k < counts.size(); ++k) out[k] = float(double(counts[k]) / n);
}

}  // namespace

void plane_histograms(const ClusterFrame& c, std::span<float> main_plane, std::span<float> secondary_plane,
                      FeatureScratch& scratch) {
  // The horizontal principal axes of the points (2-D PCA of x_r, y_r). An axis has no sign of
  // its own: the major one is made to point left of the line of sight (u_y > 0; u_y = 0:
  // away from the sensor), the minor one is it turned a quarter clockwise, so it points away
  // from the sensor. The sign flips only when the major axis lies along the line of sight.
  Axis2 u = major_axis(c.sxx, c.sxy, c.syy);
  if (u.y < 0 || (u.y == 0 && u.x < 0)) u.x = -u.x, u.y = -u.y;
  const Axis2 v{u.y, -u.x};
  scratch.main.resize(c.n), scratch.secondary.resize(c.n);
  for (std::size_t i = 0; i < c.n; ++i) {
    scratch.main[i] = c.xr[i] * u.x + c.yr[i] * u.y;
    scratch.secondary[i] = c.xr[i] * v.x + c.yr[i] * v.y;
  }
  const std::span<const double> main(scratch.main.data(), c.n), secondary(scratch.secondary.data(), c.n);
  if (!main_plane.empty()) histogram<kMainPlaneRows, kMainPlaneCols>(c, main, main_plane);
  if (!secondary_plane.empty()) histogram<kSecondaryPlaneRows, kSecondaryPlaneCols>(c, secondary, secondary_plane);
}

}  // namespace pnlidar::features::detail
