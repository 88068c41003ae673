#pragma once

// What sinks.ros draws in RViz, as one visualization_msgs/MarkerArray per frame: it opens
// with DELETEALL, so what vanished (a cluster, an ended track) vanishes from the display too.
//   ns "clusters":   every cluster's box, grey lines (sensor frame)
//   ns "detections": the boxes of the clusters the classifier saw, coloured by P(human) from
//                    blue (0) to red (1), thicker when called human (sensor frame)
//   ns "tracks":     a disc per track, green for people, grey for the others (fixed frame)
//   ns "track_ids":  the track's id above it
//   ns "velocity":   an arrow from the track along its velocity, one second long
//   ns "trails":     the track's last positions
// And geometry_msgs/PoseArray of the people, heading along their velocity.

//
// Plain C++17 header (see ros_session.h); markers_ros.h has the message side.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pnlidar::roslive {

struct BoxView {
  std::array<float, 3> min, max;
};

struct DetectionView {
  BoxView box;
  float probability = 0;  // NaN while there is no model
  bool human = false;
};

struct TrackView {
  std::int64_t id = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
  bool person = false;
  std::vector<std::array<double, 2>> trail;  // oldest first, ending at (x, y)
};

struct MarkerFrame {
  double stamp = 0;
  std::string sensor_frame;  // clusters and detections
  std::string track_frame;   // tracks: the fixed frame, or the sensor frame without a pose
  double track_z = 0;        // height of the track markers in track_frame
  std::vector<BoxView> clusters;
  std::vector<DetectionView> detections;
  std::vector<TrackView> tracks;
};

// Publishes both per frame; ensure_ros() must have run.
class MarkerPublisher {
 public:
  MarkerPublisher(const std::string& markers_topic, const std::string& people_topic);
  ~MarkerPublisher();
  MarkerPublisher(const MarkerPublisher&) = delete;
  MarkerPublisher& operator=(const MarkerPublisher&) = delete;

  void publish(const MarkerFrame& frame);
  std::string markers_topic() const;
  std::string people_topic() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::roslive
