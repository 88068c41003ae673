#pragma once

// Where a point measured in the sensor frame lies on the floor of the world frame, for a
// frame's Pose3: the first two rows of R = Rz(yaw) Ry(pitch) Rx(roll) and the translation.
// Stages that place clusters in the world (the tracker, the experts) share it, so that they
// agree on the convention.

#include <array>
#include <cmath>

#include "pnlidar/types/frame_header.h"

namespace pnlidar {

class FloorTransform {
 public:
  explicit FloorTransform(const Pose3& p) : tx_(p.x), ty_(p.y) {
    const double cr = std::cos(p.roll), sr = std::sin(p.roll);
    const double cp = std::cos(p.pitch), sp = std::sin(p.pitch);
    const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
    r_[0][0] = cy * cp, r_[0][1] = cy * sp * sr - sy * cr, r_[0][2] = cy * sp * cr + sy * sr;
    r_[1][0] = sy * cp, r_[1][1] = sy * sp * sr + cy * cr, r_[1][2] = sy * sp * cr - cy * sr;
  }
  // World x and y of sensor-frame point (px, py, pz).
  void apply(double px, double py, double pz, double& x, double& y) const {
    x = tx_ + r_[0][0] * px + r_[0][1] * py + r_[0][2] * pz;
    y = ty_ + r_[1][0] * px + r_[1][1] * py + r_[1][2] * pz;
  }
  void apply(const std::array<float, 3>& c, double& x, double& y) const { apply(c[0], c[1], c[2], x, y); }

 private:
  double r_[2][3];
  double tx_, ty_;
};

}  // namespace pnlidar
