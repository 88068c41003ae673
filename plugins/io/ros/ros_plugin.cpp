// The live ROS 1 plugin: scans from a topic, results to RViz.
#include "pnlidar/plugin.h"
#include "ros_stages.h"

PNLIDAR_PLUGIN(io_ros, "ROS 1 live: scans from a topic (sources.ros), results to RViz (sinks.ros)") {
  pnlidar::plugins::ros_io::add_ros_source(registrar);
  pnlidar::plugins::ros_io::add_ros_sink(registrar);
}
