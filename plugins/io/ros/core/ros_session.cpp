#include "ros_session.h"

#include <unistd.h>

#include <map>
#include <mutex>
#include <stdexcept>

#include <ros/ros.h>

namespace pnlidar::roslive {

void ensure_ros(double master_timeout_s) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  if (!ros::isInitialized()) {
    std::map<std::string, std::string> remappings;
    ros::init(remappings, "pnlidar_" + std::to_string(::getpid()),
              ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  }
  // Before ros::start(), which would wait for a master for ever.
  if (!ros::isStarted()) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(master_timeout_s);
    while (!ros::master::check()) {
      if (ros::WallTime::now() > deadline)
        throw std::runtime_error("no ROS master at " + master_uri() + " (is roscore running? ROS_MASTER_URI)");
      ros::WallDuration(0.1).sleep();
    }
    ros::start();
  }
}

bool ros_ok() { return ros::isInitialized() && ros::ok(); }

std::string master_uri() { return ros::master::getURI(); }

}  // namespace pnlidar::roslive
