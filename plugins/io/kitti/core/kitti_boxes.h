#pragma once

// KITTI boxes between the rectified camera frame and the LiDAR frame, and the points inside.

#include <array>

#include "pnlidar/geometry/angles.h"
#include "pnlidar/io/kitti_calib.h"
#include "pnlidar/io/kitti_labels.h"

namespace pnlidar::kitti {

// An upright box in the LiDAR frame: `length` along the heading `yaw` (about +z, from +x),
// `width` across it, `height` along z.
struct LidarBox {
  std::array<double, 3> centre{0, 0, 0};
  double length = 0, width = 0, height = 0;
  double yaw = 0;  // radians, in (-pi, pi]
};

// The label's bottom centre is taken to the LiDAR frame and lifted by h/2 along the LiDAR z
// axis (the convention of OpenPCDet and of derived_label_lidar/); the heading is the
// camera-frame direction (cos ry, 0, -sin ry) taken through the calibration, so the small
// rotation between camera and LiDAR is kept rather than assuming yaw = -ry - pi/2.
LidarBox camera_to_lidar(const KittiObject& o, const KittiCalib& calib);

// The inverse, for writing labels: fills h w l x y z ry and alpha; the image box from P2
// when the calibration has it and the box is in front of the camera, else -1 -1 -1 -1.
void lidar_to_camera(const LidarBox& box, const KittiCalib& calib, KittiObject& o);

// Inside the box: strictly within the length and width faces, within the height faces
// inclusive (OpenPCDet's points_in_boxes rule; it reproduces every count in
// derived_label_lidar/).
bool inside(const LidarBox& box, float x, float y, float z);

// The axis-aligned box around the rotated one (the form of the L-CAS labels).
void axis_aligned_bounds(const LidarBox& box, std::array<float, 3>& min, std::array<float, 3>& max);

// Wraps an angle into (-pi, pi].
using geometry::wrap_angle;

}  // namespace pnlidar::kitti
