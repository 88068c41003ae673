#pragma once

// The nested rings of adaptive clustering (Yan, Duckett & Bellotto 2020, Sec. 4.1).
//
// Eq. 2 gives the expected gap between two adjacent scan channels at range r: d* = 2 r tan(Θ/2).
// For the thresholds d*_i = Δd · i (i = 1, 2, ...) its inverse gives r_i = d*_i / (2 tan(Θ/2)),
// and ring i covers the ranges (R_{i-1}, R_i] with R_i = floor(r_i), R_0 = 0, clustered with
// tolerance d*_i. Rings whose outer radius exceeds max_range are dropped (so are their points).
// Θ = 2° (VLP-16), Δd = 0.1 m, max_range 40 m give R = 2, 5, 8, 11, 14, 17, 20, 22, 25, 28, 31,
// 34, 37, 40: the widths 2,3,3,3,3,3,3,2,3,3,3,3,3,3 of the authors' code.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pnlidar/clustering/types.h"

namespace pnlidar::clustering {

enum class RangeMode {
  k3d,  // sqrt(x² + y² + z²), as the authors' code
  k2d,  // sqrt(x² + y²), the horizontal range of the paper's text
};

class RingLayout {
 public:
  // Throws std::invalid_argument for values that give no usable layout (see problem()).
  RingLayout(double vertical_resolution_deg, double delta_d, double max_range);
  // Rings given directly (outer radii ascending, one tolerance each); for tests.
  RingLayout(std::vector<double> outer_radii, std::vector<double> tolerances);

  // Why these values give no usable layout, or "" when they do.
  static std::string problem(double vertical_resolution_deg, double delta_d, double max_range);
  static constexpr std::size_t kMaxRings = 100000;

  std::size_t size() const { return radius_.size(); }
  double outer_radius(std::size_t ring) const { return radius_[ring]; }
  double inner_radius(std::size_t ring) const { return ring ? radius_[ring - 1] : 0.0; }
  double tolerance(std::size_t ring) const { return tolerance_[ring]; }
  std::span<const double> outer_radii() const { return radius_; }

  // The ring holding squared range r2 (computed in double): r2 in (R_{i-1}², R_i²]; -1 for
  // r2 = 0 and beyond the last ring.
  int ring_of(double r2) const;

 private:
  void build_lookup();
  std::vector<double> radius_;
  std::vector<double> radius2_;
  std::vector<double> tolerance_;
  std::vector<std::int32_t> guess_;  // by floor(range): a ring near the answer
};

inline double squared_range(const CloudView& c, std::size_t i, RangeMode mode) {
  const double x = c.x(i), y = c.y(i), z = c.z(i);
  return mode == RangeMode::k3d ? x * x + y * y + z * z : x * x + y * y;
}

// Points sorted into rings (counting sort, ascending point index within each ring).
struct RingAssignment {
  std::vector<std::int32_t> ring_of_point;  // -1: in no ring
  std::vector<double> r2;                   // squared range of every point
  std::vector<std::uint32_t> begin;         // ring k: items[begin[k], begin[k+1])
  std::vector<std::uint32_t> items;

  void assign(const CloudView& cloud, const RingLayout& layout, RangeMode mode);
  std::span<const std::uint32_t> ring(std::size_t k) const {
    return {items.data() + begin[k], begin[k + 1] - begin[k]};
  }
};

}  // namespace pnlidar::clustering
