#pragma once

// The ROS message side of cloud_message.h, for core/*.cpp and the C++17 core tests only.

#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>

#include "cloud_message.h"

namespace pnlidar::roslive {

ros::Time to_ros_time(double stamp);  // throws std::invalid_argument: negative, NaN
void fill_points_message(const CloudPoint* points, std::size_t n, double stamp, const std::string& frame_id,
                         sensor_msgs::PointCloud2& out);
void fill_segments_message(const CloudPoint* points, const std::uint32_t* segment_of, std::size_t n, double stamp,
                           const std::string& frame_id, sensor_msgs::PointCloud2& out);

}  // namespace pnlidar::roslive
