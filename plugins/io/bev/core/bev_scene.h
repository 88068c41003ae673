#pragma once

// What a bird's-eye view shows of one frame, in the world frame (metres), with no framework
// type in it: points coloured by height, boxes, tracks with their trails, the sensor and its
// path. The stage fills it from the pipeline's streams; the renderer draws it.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pnlidar::bev {

struct Xy {
  double x = 0, y = 0;
};

struct ScenePoint {
  float x = 0, y = 0;  // world
  float z = 0;         // height in the sensor frame, for the colour
};

enum class BoxKind {
  Cluster,        // a cluster, nothing said of it
  Detection,      // classified human, no truth to check it against: coloured by P(human)
  TruePositive,   // classified human and overlapping a labelled person
  FalsePositive,  // classified human, overlapping no labelled person
  Truth,          // a labelled person
};

struct SceneBox {
  std::array<Xy, 4> corners;  // the footprint, world frame, in order around it
  BoxKind kind = BoxKind::Cluster;
  float probability = std::numeric_limits<float>::quiet_NaN();
};

struct SceneTrack {
  std::int64_t id = 0;
  std::vector<Xy> trail;  // oldest first; the last is where it is now
  Xy velocity;            // m/s
  bool observed = true;   // updated by a cluster this frame (else it coasts: drawn dashed)
};

struct Scene {
  std::uint64_t sequence = 0;
  double stamp = 0;  // s
  Xy sensor;
  double sensor_yaw = 0;     // rad
  std::vector<Xy> sensor_path;  // oldest first
  std::vector<ScenePoint> points;
  std::vector<SceneBox> boxes;
  std::vector<SceneTrack> tracks;
  bool truth_known = false;  // TP/FP colours and truth boxes in the legend
  std::string title;         // e.g. the pipeline's name
};

struct Style {
  int size_px = 800;       // the image is square
  double range_m = 25;     // from the sensor to the image's edge
  float z_low = -1.0f;     // m, sensor frame: the bottom of the colour scale
  float z_high = 1.5f;     // m: its top
  bool legend = true;
  double ring_step_m = 5;  // range rings around the sensor (0: none)
  double max_trail_step_m = 1.0;  // a longer step between two points of a trail is not drawn
};

}  // namespace pnlidar::bev
