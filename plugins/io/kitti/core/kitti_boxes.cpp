#include "kitti_boxes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace pnlidar::kitti {

LidarBox camera_to_lidar(const KittiObject& o, const KittiCalib& calib) {
  LidarBox b;
  const Eigen::Vector3d bottom = calib.to_velo(Eigen::Vector3d(o.x, o.y, o.z));
  b.centre = {bottom.x(), bottom.y(), bottom.z() + 0.5 * o.h};
  const Eigen::Vector3d heading =
      calib.direction_to_velo(Eigen::Vector3d(std::cos(double(o.ry)), 0.0, -std::sin(double(o.ry))));
  b.yaw = wrap_angle(std::atan2(heading.y(), heading.x()));
  b.length = o.l, b.width = o.w, b.height = o.h;
  return b;
}

void lidar_to_camera(const LidarBox& b, const KittiCalib& calib, KittiObject& o) {
  const Eigen::Vector3d bottom =
      calib.to_rect(Eigen::Vector3d(b.centre[0], b.centre[1], b.centre[2] - 0.5 * b.height));
  const Eigen::Vector3d heading = calib.direction_to_rect(Eigen::Vector3d(std::cos(b.yaw), std::sin(b.yaw), 0.0));
  const double ry = wrap_angle(std::atan2(-heading.z(), heading.x()));
  o.h = float(b.height), o.w = float(b.width), o.l = float(b.length);
  o.x = float(bottom.x()), o.y = float(bottom.y()), o.z = float(bottom.z());
  o.ry = float(ry);
  o.alpha = float(wrap_angle(ry - std::atan2(bottom.x(), bottom.z())));

  o.bbox = {-1, -1, -1, -1};
  if (!calib.has_p2) return;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  double u_min = 1e30, v_min = 1e30, u_max = -1e30, v_max = -1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const double dl = (corner & 1 ? 0.5 : -0.5) * b.length, dw = (corner & 2 ? 0.5 : -0.5) * b.width;
    const double dh = (corner & 4 ? 0.5 : -0.5) * b.height;
    const Eigen::Vector3d velo(b.centre[0] + c * dl - s * dw, b.centre[1] + s * dl + c * dw, b.centre[2] + dh);
    const Eigen::Vector3d image = calib.p2 * calib.to_rect(velo).homogeneous();
    if (image.z() < 0.1) return;  // behind the camera: no image box
    u_min = std::min(u_min, image.x() / image.z()), u_max = std::max(u_max, image.x() / image.z());
    v_min = std::min(v_min, image.y() / image.z()), v_max = std::max(v_max, image.y() / image.z());
  }
  o.bbox = {float(u_min), float(v_min), float(u_max), float(v_max)};
}

bool inside(const LidarBox& b, float x, float y, float z) {
  const double dz = double(z) - b.centre[2];
  if (std::fabs(dz) > 0.5 * b.height) return false;
  const double dx = double(x) - b.centre[0], dy = double(y) - b.centre[1];
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double along = dx * c + dy * s, across = -dx * s + dy * c;
  return std::fabs(along) < 0.5 * b.length && std::fabs(across) < 0.5 * b.width;
}

void axis_aligned_bounds(const LidarBox& b, std::array<float, 3>& min, std::array<float, 3>& max) {
  const double c = std::fabs(std::cos(b.yaw)), s = std::fabs(std::sin(b.yaw));
  const double half[3] = {0.5 * (c * b.length + s * b.width), 0.5 * (s * b.length + c * b.width), 0.5 * b.height};
  for (int a = 0; a < 3; ++a) {
    min[std::size_t(a)] = float(b.centre[std::size_t(a)] - half[a]);
    max[std::size_t(a)] = float(b.centre[std::size_t(a)] + half[a]);
  }
}

}  // namespace pnlidar::kitti
