#pragma once

// Where the sensor was when a live scan was taken, in the fixed frame: from nav_msgs/Odometry
// (the robot's pose, plus where the sensor sits on it) or from tf (the transform from the
// fixed frame to the cloud's own frame, mounting included).

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "pnlidar/velodyne/pose_track.hpp"

namespace pnlidar::roslive {

struct PoseSettings {
  enum class Kind { None, Odometry, Tf };
  Kind kind = Kind::None;
  std::string odom_topic = "/odom";
  std::string fixed_frame = "odom";
  std::array<double, 3> sensor_offset{0, 0, 0};  // odometry: the sensor in the robot's frame, m
  double timeout_s = 0.05;     // how long a scan waits for its pose to arrive
  double tolerance_s = 0.2;    // a pose further than this from the scan's stamp is stale
};

class PoseSource {
 public:
  // Subscribes (odometry) or starts listening to tf. ros must be up (ensure_ros()).
  explicit PoseSource(PoseSettings settings);
  ~PoseSource();
  PoseSource(const PoseSource&) = delete;
  PoseSource& operator=(const PoseSource&) = delete;

  bool enabled() const { return settings_.kind != PoseSettings::Kind::None; }
  // The sensor's pose for a scan stamped `stamp` in `frame_id`; nullopt with the reason in
  // `why` when there is none within the tolerance (missing, stale, unknown frame).
  std::optional<velodyne::TimedPose> at(double stamp, const std::string& frame_id, std::string& why);

 private:
  std::optional<velodyne::TimedPose> from_odometry(double stamp, std::string& why);
  std::optional<velodyne::TimedPose> from_tf(double stamp, const std::string& frame_id, std::string& why);

  PoseSettings settings_;
  std::mutex mutex_;
  velodyne::PoseTrack odometry_;
  double newest_odometry_ = -1;
  struct Odometry;
  std::unique_ptr<Odometry> odometry_subscriber_;
  struct Tf;
  std::unique_ptr<Tf> tf_;
};

}  // namespace pnlidar::roslive
