#include "node_params.h"

#include <algorithm>
#include <cstdio>

#include <ros/ros.h>

namespace pnlidar::ros_node {

namespace {

// A parameter that may be a list of strings (rosparam, a launch file) or one string of items
// separated by ';' (the command line: _set:="a.b=1;c.d=2").
std::vector<std::string> string_list(const ros::NodeHandle& nh, const std::string& name) {
  std::vector<std::string> list;
  if (nh.getParam(name, list)) return list;
  std::string one;
  if (!nh.getParam(name, one)) return list;
  std::size_t start = 0;
  while (start <= one.size()) {
    const std::size_t end = std::min(one.find(';', start), one.size());
    std::string item = one.substr(start, end - start);
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    if (first != std::string::npos) list.push_back(item.substr(first, last - first + 1));
    start = end + 1;
  }
  return list;
}

}  // namespace

std::optional<NodeOptions> start_node(int& argc, char** argv) {
  ros::init(argc, argv, "pnlidar", ros::init_options::NoSigintHandler);
  ros::NodeHandle nh("~");
  NodeOptions o;
  if (!nh.getParam("pipeline", o.pipeline) || o.pipeline.empty()) {
    std::fprintf(stderr, "pnlidar_ros: the private parameter ~pipeline (a pipeline file) is required, e.g. "
                         "pnlidar_ros _pipeline:=pipelines/ros/live.yaml\n");
    return std::nullopt;
  }
  o.sets = string_list(nh, "set");
  o.plugin_paths = string_list(nh, "plugin_path");
  nh.param<std::string>("output", o.output, "");
  nh.param<std::string>("model", o.model, "");
  nh.param("resume", o.resume, true);
  int value = 0;
  if (nh.getParam("seed", value)) o.seed = std::uint64_t(value);
  if (nh.getParam("frames", value) && value > 0) o.frames = std::uint64_t(value);
  return o;
}

void shutdown_node() {
  if (ros::isStarted()) ros::shutdown();
}

}  // namespace pnlidar::ros_node
