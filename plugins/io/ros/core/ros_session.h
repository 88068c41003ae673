#pragma once

// One ROS 1 client per process: the stages join the one pnlidar_ros started, or start their
// own under `pnlidar run` (an anonymous node "pnlidar_<pid>", no signal handler of its own so
// Ctrl-C still ends the run cleanly).
//
// The headers of core/ are plain C++17 with no ROS type in them: ROS 1's generated messages do
// not compile as C++20 (std::allocator<void>::rebind), so only core/*.cpp see ROS, built as
// C++17, and the C++20 stages use these headers.

#include <string>

namespace pnlidar::roslive {

// Starts the ROS client if nobody has. Throws std::runtime_error when no master answers
// within `master_timeout_s` (naming ROS_MASTER_URI), so a missing roscore is an error at open.
void ensure_ros(double master_timeout_s);

// False once the node is shutting down (ros::ok()).
bool ros_ok();

// The master's URI, for messages.
std::string master_uri();

}  // namespace pnlidar::roslive
