#pragma once

// The ROS plugins' stages, each registered from its own file.

#include "pnlidar/plugin.h"

namespace pnlidar::plugins::ros_io {

void add_ros_source(Registrar& r);   // sources.ros
void add_ros_sink(Registrar& r);     // sinks.ros
void add_rosbag_sink(Registrar& r);  // sinks.rosbag

}  // namespace pnlidar::plugins::ros_io
