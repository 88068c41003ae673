#pragma once

#include <cstdint>
#include <vector>

#include "path.hpp"
#include "pnlidar/sim/scenario.hpp"

namespace pnlidar::sim::detail {

// The sensor's true pose at each frame: still, or driving the robot's waypoint path.
class RobotTrajectory {
 public:
  RobotTrajectory(const Scenario& scenario);
  bool stationary() const { return path_.empty(); }
  Pose at_frame(std::size_t frame) const;

 private:
  RobotSpec robot_;
  PathFollower path_;
  double rate_hz_;
  double mount_height_;
};

// Dead reckoning from noisy increments of the true motion, so that the error grows with
// distance driven like wheel odometry. The noise of step k is drawn from (seed, k) alone;
// checkpoints every kCheckpointSpacing frames make any frame cheap to reach.
class Odometry {
 public:
  Odometry(const RobotTrajectory& trajectory, std::size_t frames, const OdometryNoise& noise,
           std::uint64_t seed);
  Pose at_frame(std::size_t frame) const;

  static constexpr std::size_t kCheckpointSpacing = 256;

 private:
  Pose step(const Pose& odom, std::size_t frame) const;  // from frame - 1 to frame

  const RobotTrajectory& trajectory_;
  OdometryNoise noise_;
  std::uint64_t seed_;
  std::vector<Pose> checkpoints_;
};

}  // namespace pnlidar::sim::detail
