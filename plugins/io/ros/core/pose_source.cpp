#include "pose_source.h"

#include <cmath>
#include <thread>

#include <fmt/format.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "cloud_messages_ros.h"

namespace pnlidar::roslive {

namespace v = pnlidar::velodyne;

struct PoseSource::Tf {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener{buffer};
};

// Its own callback queue and thread, as RawSubscriber: nobody need spin the global queue.
struct PoseSource::Odometry {
  ros::CallbackQueue queue;
  ros::NodeHandle node;
  ros::Subscriber subscriber;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  Odometry() { node.setCallbackQueue(&queue); }
  ~Odometry() {
    if (spinner) spinner->stop();
    subscriber.shutdown();
  }
};

namespace {

v::TimedPose pose_of(double stamp, double x, double y, double z, double qx, double qy, double qz, double qw) {
  v::TimedPose t;
  t.stamp = stamp;
  t.x = x, t.y = y, t.z = z;
  tf2::Matrix3x3(tf2::Quaternion(qx, qy, qz, qw)).getRPY(t.roll, t.pitch, t.yaw);
  return t;
}

std::string strip_slash(const std::string& s) { return !s.empty() && s[0] == '/' ? s.substr(1) : s; }

}  // namespace

PoseSource::PoseSource(PoseSettings settings)
    : settings_(std::move(settings)), odometry_(v::PoseTrack::Match::Nearest, settings_.tolerance_s) {
  settings_.fixed_frame = strip_slash(settings_.fixed_frame);
  if (settings_.kind == PoseSettings::Kind::Odometry) {
    odometry_subscriber_ = std::make_unique<Odometry>();
    odometry_subscriber_->subscriber = odometry_subscriber_->node.subscribe<nav_msgs::Odometry>(
        settings_.odom_topic, 50, [this](const nav_msgs::Odometry::ConstPtr& m) {
          const auto& p = m->pose.pose;
          const double stamp = m->header.stamp.toSec();
          std::lock_guard lock(mutex_);
          odometry_.add(pose_of(stamp, p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                                p.orientation.z, p.orientation.w));
          newest_odometry_ = std::max(newest_odometry_, stamp);
          odometry_.forget_before(newest_odometry_ - 10.0);
        });
    odometry_subscriber_->spinner = std::make_unique<ros::AsyncSpinner>(1, &odometry_subscriber_->queue);
    odometry_subscriber_->spinner->start();
  } else if (settings_.kind == PoseSettings::Kind::Tf) {
    tf_ = std::make_unique<Tf>();
  }
}

PoseSource::~PoseSource() = default;

std::optional<v::TimedPose> PoseSource::at(double stamp, const std::string& frame_id, std::string& why) {
  switch (settings_.kind) {
    case PoseSettings::Kind::None:
      why = "pose: none";
      return std::nullopt;
    case PoseSettings::Kind::Odometry:
      return from_odometry(stamp, why);
    case PoseSettings::Kind::Tf:
      return from_tf(stamp, frame_id, why);
  }
  return std::nullopt;
}

std::optional<v::TimedPose> PoseSource::from_odometry(double stamp, std::string& why) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(settings_.timeout_s);
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      // Settled: a pose at or after the scan is known, so waiting cannot find a nearer one.
      if (newest_odometry_ >= stamp || std::chrono::steady_clock::now() >= deadline) {
        if (auto p = odometry_.at(stamp)) {
          const auto& o = settings_.sensor_offset;
          return v::mounted(*p, o[0], o[1], o[2]);
        }
        why = newest_odometry_ < 0 ? fmt::format("no odometry on {} yet", settings_.odom_topic)
                                   : fmt::format("odometry on {} is stale: the newest is {:.3f} s from the scan",
                                                 settings_.odom_topic, std::fabs(stamp - newest_odometry_));
        return std::nullopt;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::optional<v::TimedPose> PoseSource::from_tf(double stamp, const std::string& frame_id, std::string& why) {
  const std::string child = strip_slash(frame_id);
  geometry_msgs::TransformStamped t;
  try {
    t = tf_->buffer.lookupTransform(settings_.fixed_frame, child, to_ros_time(stamp), ros::Duration(settings_.timeout_s));
  } catch (const tf2::TransformException& exact) {
    // The newest transform, if it is recent enough (tf published a little behind the scans).
    try {
      t = tf_->buffer.lookupTransform(settings_.fixed_frame, child, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      why = fmt::format("no tf from {} to {}: {}", settings_.fixed_frame, child, e.what());
      return std::nullopt;
    }
    const double age = stamp - t.header.stamp.toSec();
    if (std::fabs(age) > settings_.tolerance_s) {
      why = fmt::format("tf from {} to {} is stale: the newest is {:.3f} s from the scan ({})", settings_.fixed_frame,
                        child, std::fabs(age), exact.what());
      return std::nullopt;
    }
  }
  const auto& tr = t.transform.translation;
  const auto& q = t.transform.rotation;
  return pose_of(stamp, tr.x, tr.y, tr.z, q.x, q.y, q.z, q.w);
}

}  // namespace pnlidar::roslive
