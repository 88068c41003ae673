#pragma once

// Where the sensor stands in the world, and what that makes of sensor-frame points and boxes;
// the overlap test that tells a detection of a person from a false one. Framework-free.

#include <algorithm>
#include <array>
#include <cmath>

#include "bev_scene.h"

namespace pnlidar::bev {

// x' = R p + t with R = Rz(yaw) Ry(pitch) Rx(roll), as the tracker places clusters.
class Placement {
 public:
  Placement() = default;
  Placement(double x, double y, double z, double roll, double pitch, double yaw) : t_{x, y, z} {
    const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
                 cy = std::cos(yaw), sy = std::sin(yaw);
    r_ = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
          -sp,     cp * sr,                cp * cr};
  }
  Xy apply(double x, double y, double z) const {
    return {r_[0] * x + r_[1] * y + r_[2] * z + t_[0], r_[3] * x + r_[4] * y + r_[5] * z + t_[1]};
  }
  Xy position() const { return {t_[0], t_[1]}; }
  // The footprint of a sensor-frame box, at its mid height.
  std::array<Xy, 4> footprint(const float lo[3], const float hi[3]) const {
    const double z = 0.5 * (double(lo[2]) + double(hi[2]));
    return {apply(lo[0], lo[1], z), apply(hi[0], lo[1], z), apply(hi[0], hi[1], z), apply(lo[0], hi[1], z)};
  }

 private:
  std::array<double, 9> r_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> t_{0, 0, 0};
};

// Intersection over union of two axis-aligned boxes (min x y z, max x y z): the paper's test
// of a detection against a labelled person.
inline double box_iou(const float alo[3], const float ahi[3], const float blo[3], const float bhi[3]) {
  double inter = 1, va = 1, vb = 1;
  for (int k = 0; k < 3; ++k) {
    inter *= std::max(0.0, double(std::min(ahi[k], bhi[k])) - double(std::max(alo[k], blo[k])));
    va *= std::max(0.0, double(ahi[k]) - double(alo[k]));
    vb *= std::max(0.0, double(bhi[k]) - double(blo[k]));
  }
  const double u = va + vb - inter;
  return u > 0 ? inter / u : 0.0;
}

}  // namespace pnlidar::bev
