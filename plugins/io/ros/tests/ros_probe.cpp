// ros_probe: the listening end of the ROS tests. Records what arrives on a scan topic (raw),
// on sinks.ros's markers and on its people poses, with the steady-clock arrival times, into
// <dir>/input.csv, markers.csv and people.csv; exits once nothing has come for --idle seconds
// after the first message, or after --timeout seconds.
//   ros_probe <dir> [--input /velodyne_points] [--markers /pnlidar/markers]
//             [--people /pnlidar/people] [--idle 3] [--timeout 120]

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include <geometry_msgs/PoseArray.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "raw_subscriber.h"
#include "ros_session.h"

namespace live = pnlidar::roslive;

namespace {

struct Recorder {
  std::mutex mutex;
  std::ofstream input, markers, people;
  double last = 0;  // steady seconds of the last message, 0 before the first
  void touch() { last = live::steady_seconds(); }
};

// The stamp of a serialized message with a std_msgs/Header first: seq, secs, nsecs.
double header_stamp(const std::vector<std::uint8_t>& b) {
  if (b.size() < 12) return -1;
  std::uint32_t secs, nsecs;
  std::memcpy(&secs, b.data() + 4, 4);
  std::memcpy(&nsecs, b.data() + 8, 4);
  return secs + nsecs * 1e-9;
}

void on_markers(Recorder& r, const visualization_msgs::MarkerArray& a) {
  std::map<std::string, int> per_ns;
  double stamp = -1;
  for (const auto& m : a.markers) {
    if (m.action == visualization_msgs::Marker::DELETEALL) continue;
    ++per_ns[m.ns];
    stamp = m.header.stamp.toSec();
  }
  std::lock_guard lock(r.mutex);
  r.markers << std::fixed << stamp << ',' << live::steady_seconds() << ',' << a.markers.size() << ','
            << per_ns["tracks"] << ',' << per_ns["detections"] << ',' << per_ns["clusters"] << '\n';
  r.touch();
}

void on_people(Recorder& r, const geometry_msgs::PoseArray& p) {
  std::lock_guard lock(r.mutex);
  for (const auto& pose : p.poses)
    r.people << std::fixed << p.header.stamp.toSec() << ',' << p.header.frame_id << ',' << pose.position.x << ','
             << pose.position.y << '\n';
  if (p.poses.empty()) r.people << std::fixed << p.header.stamp.toSec() << ',' << p.header.frame_id << ",,\n";
  r.touch();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ros_probe <dir> [--input T] [--markers T] [--people T] [--idle S] [--timeout S]\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::string input = "/velodyne_points", markers = "/pnlidar/markers", people = "/pnlidar/people";
  double idle = 3, timeout = 120;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--input") input = v;
    else if (k == "--markers") markers = v;
    else if (k == "--people") people = v;
    else if (k == "--idle") idle = std::stod(v);
    else if (k == "--timeout") timeout = std::stod(v);
  }
  live::ensure_ros(10.0);
  Recorder r;
  r.input.open(dir + "/input.csv");
  r.markers.open(dir + "/markers.csv");
  r.people.open(dir + "/people.csv");
  r.input << "stamp,arrival\n";
  r.markers << "stamp,arrival,markers,tracks,detections,clusters\n";
  r.people << "stamp,frame,x,y\n";
  ros::NodeHandle nh;
  live::RawSubscriber scans(input, 10, [&](std::shared_ptr<const live::RawMessage> m) {
    std::lock_guard lock(r.mutex);
    r.input << std::fixed << header_stamp(m->bytes) << ',' << m->received << '\n';
    r.touch();
  });
  auto s1 = nh.subscribe<visualization_msgs::MarkerArray>(markers, 50, [&](const auto& a) { on_markers(r, *a); },
                                                           ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  auto s2 = nh.subscribe<geometry_msgs::PoseArray>(people, 50, [&](const auto& p) { on_people(r, *p); });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  std::printf("ros_probe: listening to %s, %s and %s\n", input.c_str(), markers.c_str(), people.c_str());
  std::fflush(stdout);
  const double start = live::steady_seconds();
  while (ros::ok()) {
    ros::WallDuration(0.1).sleep();
    const double now = live::steady_seconds();
    std::lock_guard lock(r.mutex);
    if ((r.last > 0 && now - r.last > idle) || now - start > timeout) break;
  }
  spinner.stop();
  ros::shutdown();
  return 0;
}
