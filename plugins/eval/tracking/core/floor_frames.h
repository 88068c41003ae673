#pragma once

// Where a ground-truth object is on the floor, in the frame the tracker works in.
// Framework-free, header only.
//
// Poses are the sensor's in a fixed frame, rotation R = Rz(yaw) Ry(pitch) Rx(roll) (the
// framework's Pose3 convention). Between the true world frame and the odometry frame only
// x, y and yaw are used: both describe the same robot on the same flat floor, and positions
// compared here are floor positions.

#include <array>
#include <cmath>

namespace pnlidar::eval {

struct SensorPose {
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0;  // radians
};

struct FloorPoint {
  double x = 0, y = 0;
};

// A point measured in the sensor frame, placed in the pose's frame (x and y kept).
inline FloorPoint sensor_to_fixed(const SensorPose& pose, const std::array<float, 3>& p) {
  const double cr = std::cos(pose.roll), sr = std::sin(pose.roll);
  const double cp = std::cos(pose.pitch), sp = std::sin(pose.pitch);
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double px = p[0], py = p[1], pz = p[2];
  // First two rows of Rz(yaw) Ry(pitch) Rx(roll).
  const double x = cy * cp * px + (cy * sp * sr - sy * cr) * py + (cy * sp * cr + sy * sr) * pz;
  const double y = sy * cp * px + (sy * sp * sr + cy * cr) * py + (sy * sp * cr - cy * sr) * pz;
  return {pose.x + x, pose.y + y};
}

// A floor position in the true world frame, moved to where the robot's odometry frame has
// it: T_odom_sensor * inverse(T_world_sensor), in the plane. The point keeps its place
// relative to the robot, so odometry drift is not charged to the tracker.
inline FloorPoint world_to_odometry(const SensorPose& true_pose, const SensorPose& odom_pose, FloorPoint p) {
  const double dx = p.x - true_pose.x, dy = p.y - true_pose.y;
  const double ct = std::cos(true_pose.yaw), st = std::sin(true_pose.yaw);
  const double sx = ct * dx + st * dy, sy = -st * dx + ct * dy;  // relative to the robot
  const double co = std::cos(odom_pose.yaw), so = std::sin(odom_pose.yaw);
  return {odom_pose.x + co * sx - so * sy, odom_pose.y + so * sx + co * sy};
}

}  // namespace pnlidar::eval
