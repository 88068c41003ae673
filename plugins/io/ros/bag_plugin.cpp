// Writing ROS 1 bags needs no ROS client, so it is a plugin of its own: `pnlidar convert`
// and `simulate` load it without roscpp.
#include "pnlidar/plugin.h"
#include "ros_stages.h"

PNLIDAR_PLUGIN(io_rosbag_writer, "ROS 1 bags: scans and poses written for rosbag play (sinks.rosbag)") {
  pnlidar::plugins::ros_io::add_rosbag_sink(registrar);
}
