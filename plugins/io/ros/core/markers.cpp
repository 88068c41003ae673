#include <cmath>

#include "cloud_messages_ros.h"
#include "markers_ros.h"

namespace pnlidar::roslive {

namespace {

using visualization_msgs::Marker;

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r, c.g = g, c.b = b, c.a = a;
  return c;
}

// Blue at 0, red at 1, through violet; grey while there is no model (NaN).
std_msgs::ColorRGBA probability_colour(float p) {
  if (!std::isfinite(p)) return rgba(0.6f, 0.6f, 0.6f);
  p = std::fmin(1.0f, std::fmax(0.0f, p));
  return rgba(p, 0.15f, 1.0f - p);
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x, p.y = y, p.z = z;
  return p;
}

Marker start(const MarkerFrame& f, const std::string& frame, const char* ns, std::int32_t id, std::int32_t type) {
  Marker m;
  m.header.stamp = to_ros_time(f.stamp);
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = rgba(1, 1, 1);
  return m;
}

// The 12 edges of a box as 24 line-list vertices.
void add_box_edges(const BoxView& b, const std_msgs::ColorRGBA& colour, Marker& m) {
  const float* lo = b.min.data();
  const float* hi = b.max.data();
  auto corner = [&](int i) { return point(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]); };
  static constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                        {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& e : kEdges) {
    m.points.push_back(corner(e[0]));
    m.points.push_back(corner(e[1]));
    m.colors.push_back(colour);
    m.colors.push_back(colour);
  }
}

void add_detections(const MarkerFrame& f, visualization_msgs::MarkerArray& out) {
  Marker seen = start(f, f.sensor_frame, "detections", 0, Marker::LINE_LIST);
  Marker human = start(f, f.sensor_frame, "detections", 1, Marker::LINE_LIST);
  seen.scale.x = 0.02;
  human.scale.x = 0.06;
  for (const DetectionView& d : f.detections) add_box_edges(d.box, probability_colour(d.probability), d.human ? human : seen);
  out.markers.push_back(std::move(seen));
  out.markers.push_back(std::move(human));
}

void add_track(const MarkerFrame& f, const TrackView& t, visualization_msgs::MarkerArray& out) {
  const auto id = std::int32_t(t.id);
  const auto colour = t.person ? rgba(0.1f, 0.85f, 0.2f) : rgba(0.55f, 0.55f, 0.55f, 0.8f);
  Marker disc = start(f, f.track_frame, "tracks", id, Marker::CYLINDER);
  disc.pose.position = point(t.x, t.y, f.track_z);
  disc.scale.x = disc.scale.y = t.person ? 0.6 : 0.4;
  disc.scale.z = 0.05;
  disc.color = colour;
  out.markers.push_back(disc);

  Marker label = start(f, f.track_frame, "track_ids", id, Marker::TEXT_VIEW_FACING);
  label.pose.position = point(t.x, t.y, f.track_z + 0.5);
  label.scale.z = 0.4;
  label.text = std::to_string(t.id);
  label.color = colour;
  out.markers.push_back(label);

  Marker arrow = start(f, f.track_frame, "velocity", id, Marker::ARROW);
  arrow.points = {point(t.x, t.y, f.track_z), point(t.x + t.vx, t.y + t.vy, f.track_z)};
  arrow.scale.x = 0.06, arrow.scale.y = 0.12, arrow.scale.z = 0.15;
  arrow.color = colour;
  out.markers.push_back(arrow);

  if (t.trail.size() < 2) return;
  Marker trail = start(f, f.track_frame, "trails", id, Marker::LINE_STRIP);
  for (const auto& p : t.trail) trail.points.push_back(point(p[0], p[1], f.track_z));
  trail.scale.x = 0.04;
  trail.color = colour;
  out.markers.push_back(std::move(trail));
}

}  // namespace

visualization_msgs::MarkerArray make_markers(const MarkerFrame& f) {
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header.stamp = to_ros_time(f.stamp);
  clear.header.frame_id = f.sensor_frame;
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  Marker boxes = start(f, f.sensor_frame, "clusters", 0, Marker::LINE_LIST);
  boxes.scale.x = 0.015;
  for (const BoxView& b : f.clusters) add_box_edges(b, rgba(0.7f, 0.7f, 0.7f, 0.6f), boxes);
  out.markers.push_back(std::move(boxes));
  add_detections(f, out);
  for (const TrackView& t : f.tracks) add_track(f, t, out);
  return out;
}

geometry_msgs::PoseArray make_people_poses(const MarkerFrame& f) {
  geometry_msgs::PoseArray out;
  out.header.stamp = to_ros_time(f.stamp);
  out.header.frame_id = f.track_frame;
  for (const TrackView& t : f.tracks) {
    if (!t.person) continue;
    geometry_msgs::Pose p;
    p.position = point(t.x, t.y, f.track_z);
    const double yaw = std::atan2(t.vy, t.vx);
    p.orientation.z = std::sin(yaw / 2);
    p.orientation.w = std::cos(yaw / 2);
    out.poses.push_back(p);
  }
  return out;
}

}  // namespace pnlidar::roslive
