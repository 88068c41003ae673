#pragma once

// Ground (and ceiling) removal by height, as the authors' detector does it: a
// pcl::PassThrough on z in the sensor frame. Framework-free.
//
// PCL's semantics: the limits are floats and inclusive (kept: z_min <= z <= z_max), and a
// point with a non-finite coordinate is dropped.

#include <cmath>
#include <limits>

namespace pnlidar::seg {

class ZPassThrough {
 public:
  ZPassThrough(double z_min, double z_max) : z_min_(float(z_min)), z_max_(float(z_max)) {}

  template <class P>
  bool keeps(const P& p) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return !(p.z < z_min_ || p.z > z_max_);
  }
  float z_min() const { return z_min_; }
  float z_max() const { return z_max_; }

 private:
  float z_min_, z_max_;
};

}  // namespace pnlidar::seg
