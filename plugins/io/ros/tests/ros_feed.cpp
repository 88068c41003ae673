// ros_feed: publishes hand-made bad PointCloud2 messages for the live test, one of each kind
// given, 0.3 s apart, after its subscribers have connected:
//   ros_feed <topic> no_xyz|empty|nan ...
//   no_xyz: one point with a single field 'a';  empty: width 0 with x, y, z;
//   nan:    two points with x, y, z, the first one's x NaN.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include "ros_session.h"

namespace {

void field(sensor_msgs::PointCloud2& m, const char* name, std::uint32_t offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  m.fields.push_back(f);
}

sensor_msgs::PointCloud2 make(const std::string& kind) {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = "velodyne";
  m.header.stamp = ros::Time::now();
  m.height = 1;
  if (kind == "no_xyz") {
    field(m, "a", 0);
    m.width = 1, m.point_step = 4;
  } else {
    field(m, "x", 0), field(m, "y", 4), field(m, "z", 8);
    m.point_step = 12;
    m.width = kind == "empty" ? 0 : 2;
  }
  m.row_step = m.point_step * m.width;
  m.data.assign(m.row_step, 0);
  if (kind == "nan") {
    const float nan = std::nanf(""), four = 4.0f;
    std::memcpy(m.data.data(), &nan, 4);
    std::memcpy(m.data.data() + 12, &four, 4);
    m.is_dense = false;
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: ros_feed <topic> no_xyz|empty|nan ...\n");
    return 2;
  }
  pnlidar::roslive::ensure_ros(10.0);
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<sensor_msgs::PointCloud2>(argv[1], 10);
  for (int i = 0; i < 50 && pub.getNumSubscribers() == 0; ++i) ros::WallDuration(0.1).sleep();
  ros::WallDuration(0.5).sleep();  // every subscriber connected
  for (int i = 2; i < argc; ++i) {
    pub.publish(make(argv[i]));
    ros::WallDuration(0.3).sleep();
  }
  ros::shutdown();
  return 0;
}
