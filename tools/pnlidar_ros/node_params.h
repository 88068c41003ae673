#pragma once

// The ROS side of pnlidar_ros: ros::init and the node's private parameters. Plain C++17 (ROS
// 1's generated messages do not compile as C++20; main.cpp, on the framework, is C++20).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pnlidar::ros_node {

struct NodeOptions {
  std::string pipeline, output;
  std::string model;  // ~model: the model file of every classifier stage (classifiers.*)
  std::vector<std::string> sets, plugin_paths;
  bool resume = true;
  std::optional<std::uint64_t> seed, frames;
};

// ros::init (no SIGINT handler of its own: the node ends the run cleanly on Ctrl-C), then the
// private parameters. nullopt after printing what is wrong.
std::optional<NodeOptions> start_node(int& argc, char** argv);
void shutdown_node();

}  // namespace pnlidar::ros_node
