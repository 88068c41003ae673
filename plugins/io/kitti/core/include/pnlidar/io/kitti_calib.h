#pragma once

// KITTI object calibration files (calib/NNNNNN.txt): "KEY: values" lines with P0..P3 (3x4
// camera projections), R0_rect (3x3 rectifying rotation), Tr_velo_to_cam and Tr_imu_to_velo
// (3x4 rigid transforms). Labels live in the rectified camera-0 frame ("rect": x right,
// y down, z forward); points in the LiDAR frame ("velo": x forward, y left, z up).

#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace pnlidar::kitti {

struct KittiCalib {
  Eigen::Matrix4d velo_to_rect = Eigen::Matrix4d::Identity();  // R0_rect * Tr_velo_to_cam
  Eigen::Matrix4d rect_to_velo = Eigen::Matrix4d::Identity();  // its inverse
  Eigen::Matrix<double, 3, 4> p2 = Eigen::Matrix<double, 3, 4>::Zero();  // left colour camera
  bool has_p2 = false;

  Eigen::Vector3d to_velo(const Eigen::Vector3d& rect) const;
  Eigen::Vector3d to_rect(const Eigen::Vector3d& velo) const;
  // Directions (no translation).
  Eigen::Vector3d direction_to_velo(const Eigen::Vector3d& rect) const;
  Eigen::Vector3d direction_to_rect(const Eigen::Vector3d& velo) const;
};

// Needs R0_rect and Tr_velo_to_cam (the tracking benchmark's R_rect and Tr_velo_cam too);
// P2 is optional. Throws std::runtime_error "<file>:<line>: ..." or "<file>: no ... line".
KittiCalib parse_kitti_calib(std::string_view text, const std::string& file);
KittiCalib read_kitti_calib(const std::filesystem::path& file);

}  // namespace pnlidar::kitti
