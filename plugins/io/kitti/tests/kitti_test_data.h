#pragma once

// Synthetic KITTI inputs for the tests (no KITTI data is copied into the repository), and a
// scratch folder removed afterwards.

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "pnlidar/testing/scratch_dir.h"

#include "pnlidar/io/kitti_velodyne.h"

namespace pnlidar::kitti::testing {

// A calibration shaped like KITTI's: the camera looks along LiDAR x (cam x = -velo y,
// cam y = -velo z, cam z = velo x), turned by a small yaw, 0.3 m behind the LiDAR origin
// and 7 cm below it, and a rectifying rotation of a few milliradians.
// `rect_yaw` turns the rectifying rotation about the camera's vertical axis, which also
// turns every LiDAR-frame heading.
inline std::string calib_text(double yaw = 0.01, bool with_p2 = true, double rect_yaw = -0.004) {
  Eigen::Matrix3d permute;
  permute << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Matrix3d r = permute * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(-0.02, -0.07, -0.3);
  const Eigen::Matrix3d r0 = Eigen::AngleAxisd(0.006, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                            Eigen::AngleAxisd(rect_yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto row_major = [](const auto& m) {
    std::string s;
    char buf[40];
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) {
        std::snprintf(buf, sizeof buf, " %.12e", m(i, j));
        s += buf;
      }
    return s;
  };
  Eigen::Matrix<double, 3, 4> tr;
  tr << r, t;
  Eigen::Matrix<double, 3, 4> p2;
  p2 << 700, 0, 600, 45, 0, 700, 180, -0.3, 0, 0, 1, 0.005;
  std::string text;
  if (with_p2) text += "P2:" + row_major(p2) + "\n";
  text += "R0_rect:" + row_major(r0) + "\nTr_velo_to_cam:" + row_major(tr) + "\n";
  return text;
}

inline std::string bin_of(const std::vector<VeloPoint>& points) {
  return std::string(reinterpret_cast<const char*>(points.data()), points.size() * sizeof(VeloPoint));
}

using pnlidar::testing::ScratchDir;
using pnlidar::testing::read_text;

}  // namespace pnlidar::kitti::testing
