#pragma once

// The human-size filter of Yan, Duckett & Bellotto (2020), eq. (3), as in the authors'
// detector (object3d_detector_ol.cpp). Framework-free.
//
// A cluster is kept when its axis-aligned box in the sensor frame has
//   width  w = max_x - min_x in [width.lo, width.hi]    (paper: [0.2, 1.0] m)
//   depth  d = max_y - min_y in [depth.lo, depth.hi]    (paper: [0.2, 1.0] m)
//   height h = max_z - min_z in [height.lo, height.hi]  (paper: [0.2, 2.0] m)
// and its lowest point min_z <= max_min_z (the code's cluster_min_z, 2.0 m). So "width" is
// the extent along x (forward) and "depth" along y (left), whatever the cluster's bearing.
// Every bound is inclusive and the comparison is made in single precision, as the box is.

#include <array>

namespace pnlidar::seg {

struct Interval {
  double lo = 0, hi = 0;
};

struct HumanSizeLimits {
  Interval width{0.2, 1.0};
  Interval depth{0.2, 1.0};
  Interval height{0.2, 2.0};
  double max_min_z = 2.0;
};

class HumanSizeFilter {
 public:
  explicit HumanSizeFilter(const HumanSizeLimits& limits = {})
      : lo_{float(limits.width.lo), float(limits.depth.lo), float(limits.height.lo)},
        hi_{float(limits.width.hi), float(limits.depth.hi), float(limits.height.hi)},
        max_min_z_(float(limits.max_min_z)) {}

  bool keeps(const std::array<float, 3>& min, const std::array<float, 3>& max) const {
    for (int a = 0; a < 3; ++a) {
      const float extent = max[a] - min[a];
      if (!(extent >= lo_[a] && extent <= hi_[a])) return false;  // also false for NaN
    }
    return min[2] <= max_min_z_;
  }

 private:
  std::array<float, 3> lo_, hi_;
  float max_min_z_;
};

}  // namespace pnlidar::seg
