#include "robot.hpp"

#include <cmath>
#include <numbers>

#include "pnlidar/sim/rng.hpp"

namespace pnlidar::sim::detail {
namespace {

double wrap_angle(double angle) {
  return std::remainder(angle, 2.0 * std::numbers::pi);
}

}  // namespace

RobotTrajectory::RobotTrajectory(const Scenario& scenario)
    : robot_(scenario.robot),
      path_(scenario.robot.path.waypoints, scenario.robot.path.repeat),
      rate_hz_(scenario.sensor.rate_hz),
      mount_height_(scenario.mount_height) {}

Pose RobotTrajectory::at_frame(std::size_t frame) const {
  if (stationary()) return {robot_.position.x, robot_.position.y, mount_height_, robot_.yaw};
  const double time = static_cast<double>(frame) / rate_hz_;
  const PathFollower::Sample sample = path_.at(robot_.path.start_offset + robot_.path.speed * time);
  return {sample.position.x, sample.position.y, mount_height_, sample.heading};
}

Odometry::Odometry(const RobotTrajectory& trajectory, std::size_t frames,
                   const OdometryNoise& noise, std::uint64_t seed)
    : trajectory_(trajectory), noise_(noise), seed_(derive_seed(seed, 0x0d0e7e7ULL)) {
  if (trajectory_.stationary()) return;
  Pose odom = trajectory_.at_frame(0);
  checkpoints_.push_back(odom);
  for (std::size_t frame = 1; frame < frames; ++frame) {
    odom = step(odom, frame);
    if (frame % kCheckpointSpacing == 0) checkpoints_.push_back(odom);
  }
}

Pose Odometry::at_frame(std::size_t frame) const {
  if (checkpoints_.empty()) return trajectory_.at_frame(frame);
  const std::size_t checkpoint = std::min(frame / kCheckpointSpacing, checkpoints_.size() - 1);
  Pose odom = checkpoints_[checkpoint];
  for (std::size_t k = checkpoint * kCheckpointSpacing + 1; k <= frame; ++k) odom = step(odom, k);
  return odom;
}

Pose Odometry::step(const Pose& odom, std::size_t frame) const {
  const Pose from = trajectory_.at_frame(frame - 1);
  const Pose to = trajectory_.at_frame(frame);
  // The true increment in the robot frame at `from`.
  const double dx_world = to.x - from.x;
  const double dy_world = to.y - from.y;
  const double c = std::cos(from.yaw);
  const double s = std::sin(from.yaw);
  double dx = c * dx_world + s * dy_world;
  double dy = -s * dx_world + c * dy_world;
  const double distance = std::hypot(dx, dy);
  const double turn = wrap_angle(to.yaw - from.yaw);

  // Variances proportional to distance and angle make the error a random walk whose size
  // does not depend on the frame rate.
  SplitMix64 rng(derive_seed(seed_, frame));
  const double distance_sigma = noise_.translation_per_m * std::sqrt(distance);
  const double turn_sigma = noise_.rotation_per_rad * std::sqrt(std::abs(turn)) +
                            noise_.rotation_per_m * std::sqrt(distance);
  if (distance > 0.0) {
    const double scale = (distance + distance_sigma * rng.normal()) / distance;
    dx *= scale;
    dy *= scale;
  }
  const double noisy_turn = turn + turn_sigma * rng.normal();
  const double oc = std::cos(odom.yaw);
  const double os = std::sin(odom.yaw);
  return {odom.x + oc * dx - os * dy, odom.y + os * dx + oc * dy, odom.z,
          wrap_angle(odom.yaw + noisy_turn)};
}

}  // namespace pnlidar::sim::detail
