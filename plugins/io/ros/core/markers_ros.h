#pragma once

// The message side of markers.h, for core/*.cpp and the C++17 core tests only.

#include <geometry_msgs/PoseArray.h>
#include <visualization_msgs/MarkerArray.h>

#include "markers.h"

namespace pnlidar::roslive {

visualization_msgs::MarkerArray make_markers(const MarkerFrame& frame);
geometry_msgs::PoseArray make_people_poses(const MarkerFrame& frame);

}  // namespace pnlidar::roslive
