#include "bev_renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace pnlidar::bev {

namespace {

const cv::Scalar kBackground(24, 24, 24), kRing(60, 60, 60), kText(235, 235, 235), kSensor(255, 255, 255);

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, const cv::Scalar& c = kText) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

}  // namespace

cv::Scalar box_colour(BoxKind kind, float probability) {
  switch (kind) {
    case BoxKind::Cluster: return {110, 110, 110};
    case BoxKind::TruePositive: return {80, 220, 80};
    case BoxKind::FalsePositive: return {60, 60, 240};
    case BoxKind::Truth: return {0, 215, 255};
    case BoxKind::Detection: {
      // From amber at P = 0.5 to magenta at P = 1: how sure the classifier is.
      const float t = std::isfinite(probability) ? std::clamp((probability - 0.5f) * 2.0f, 0.0f, 1.0f) : 0.0f;
      return {60 + 180 * t, 160 - 120 * t, 255};
    }
  }
  return {255, 255, 255};
}

cv::Scalar track_colour(std::int64_t id) {
  // Golden-angle hues: neighbouring ids get far-apart colours.
  const double hue = std::fmod(double(id) * 137.508, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2, 200, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

BevRenderer::BevRenderer(Style style) : style_(style) {
  style_.size_px = std::max(64, style_.size_px);
  style_.range_m = style_.range_m > 0 ? style_.range_m : 25;
  scale_ = double(style_.size_px) / (2 * style_.range_m);
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = std::uint8_t(i);
  cv::applyColorMap(ramp, height_lut_, cv::COLORMAP_TURBO);
}

cv::Point BevRenderer::pixel(const Xy& p, const Xy& centre) const {
  const double half = 0.5 * style_.size_px;
  return {int(std::lround(half + (p.x - centre.x) * scale_)), int(std::lround(half - (p.y - centre.y) * scale_))};
}

void BevRenderer::render(const Scene& s, cv::Mat& img) const {
  img.create(style_.size_px, style_.size_px, CV_8UC3);
  img.setTo(kBackground);
  draw_rings(s, img);
  draw_points(s, img);
  draw_boxes(s, img);
  draw_tracks(s, img);
  draw_sensor(s, img);
  draw_annotations(s, img);
}

void BevRenderer::draw_rings(const Scene& s, cv::Mat& img) const {
  if (style_.ring_step_m <= 0) return;
  const cv::Point c = pixel(s.sensor, s.sensor);
  for (double r = style_.ring_step_m; r < style_.range_m * 1.42; r += style_.ring_step_m)
    cv::circle(img, c, int(std::lround(r * scale_)), kRing, 1, cv::LINE_AA);
}

// One pixel per point, written straight into the rows: a scan is 30,000 of them.
void BevRenderer::draw_points(const Scene& s, cv::Mat& img) const {
  const float span = std::max(1e-3f, style_.z_high - style_.z_low);
  const cv::Vec3b* lut = height_lut_.ptr<cv::Vec3b>(0);
  for (const ScenePoint& p : s.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const cv::Point px = pixel({p.x, p.y}, s.sensor);
    if (px.x < 0 || px.y < 0 || px.x >= img.cols || px.y >= img.rows) continue;
    const int level = int(std::clamp((p.z - style_.z_low) / span, 0.0f, 1.0f) * 255.0f);
    img.at<cv::Vec3b>(px.y, px.x) = lut[level];
  }
}

void BevRenderer::draw_boxes(const Scene& s, cv::Mat& img) const {
  // Clusters first, then the labelled people, then what the classifier said: a person it found
  // shows its verdict's colour, one it missed stays in the label's.
  for (const BoxKind kind : {BoxKind::Cluster, BoxKind::Truth, BoxKind::Detection, BoxKind::FalsePositive,
                             BoxKind::TruePositive}) {
    for (const SceneBox& b : s.boxes) {
      if (b.kind != kind) continue;
      std::vector<cv::Point> corners;
      for (const Xy& c : b.corners) corners.push_back(pixel(c, s.sensor));
      const int width = kind == BoxKind::Cluster ? 1 : 2;
      cv::polylines(img, corners, true, box_colour(kind, b.probability), width, cv::LINE_AA);
      if (kind == BoxKind::Detection && std::isfinite(b.probability))
        text(img, fixed(b.probability, 2), corners[2] + cv::Point(2, -2), 0.35, box_colour(kind, b.probability));
    }
  }
}

void BevRenderer::draw_tracks(const Scene& s, cv::Mat& img) const {
  for (const SceneTrack& t : s.tracks) {
    if (t.trail.empty()) continue;
    const cv::Scalar colour = track_colour(t.id);
    // A step no one walks between two scans (an identity handed to another person) breaks the line.
    std::vector<cv::Point> piece;
    for (std::size_t k = 0; k < t.trail.size(); ++k) {
      if (k > 0 && std::hypot(t.trail[k].x - t.trail[k - 1].x, t.trail[k].y - t.trail[k - 1].y) > style_.max_trail_step_m) {
        cv::polylines(img, piece, false, colour, 1, cv::LINE_AA);
        piece.clear();
      }
      piece.push_back(pixel(t.trail[k], s.sensor));
    }
    cv::polylines(img, piece, false, colour, 1, cv::LINE_AA);
    const cv::Point now = piece.back();
    cv::circle(img, now, 4, colour, t.observed ? cv::FILLED : 1, cv::LINE_AA);
    const Xy ahead{t.trail.back().x + t.velocity.x, t.trail.back().y + t.velocity.y};
    if (std::hypot(t.velocity.x, t.velocity.y) > 0.05)
      cv::arrowedLine(img, now, pixel(ahead, s.sensor), colour, 2, cv::LINE_AA, 0, 0.25);
    text(img, std::to_string(t.id), now + cv::Point(6, -6), 0.45, colour);
  }
}

void BevRenderer::draw_sensor(const Scene& s, cv::Mat& img) const {
  std::vector<cv::Point> path;
  for (const Xy& p : s.sensor_path) path.push_back(pixel(p, s.sensor));
  if (path.size() > 1) cv::polylines(img, path, false, cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  // A triangle pointing along the sensor's heading, 1 m long at any scale.
  const double c = std::cos(s.sensor_yaw), sn = std::sin(s.sensor_yaw);
  auto at = [&](double fwd, double left) {
    return pixel({s.sensor.x + fwd * c - left * sn, s.sensor.y + fwd * sn + left * c}, s.sensor);
  };
  const std::vector<cv::Point> tri = {at(0.8, 0), at(-0.4, 0.35), at(-0.4, -0.35)};
  cv::fillConvexPoly(img, tri, kSensor, cv::LINE_AA);
}

void BevRenderer::draw_annotations(const Scene& s, cv::Mat& img) const {
  const int h = img.rows;
  text(img, (s.title.empty() ? std::string() : s.title + "  ") + "frame " + std::to_string(s.sequence) + "  t = " +
                fixed(s.stamp, 1) + " s",
       {10, 20}, 0.5);
  // Scale bar: 5 m (or 1 m when the view is small), bottom left.
  const double bar_m = style_.range_m >= 10 ? 5 : 1;
  const int bar = int(std::lround(bar_m * scale_));
  cv::line(img, {10, h - 14}, {10 + bar, h - 14}, kText, 2);
  text(img, fixed(bar_m, 0) + " m", {14 + bar, h - 10});
  // Height scale, bottom right.
  const int bar_left = img.cols - 160;
  for (int i = 0; i < 100; ++i) {
    const cv::Vec3b c = height_lut_.at<cv::Vec3b>(0, i * 255 / 99);
    cv::line(img, {bar_left + i, h - 20}, {bar_left + i, h - 10}, cv::Scalar(c[0], c[1], c[2]));
  }
  text(img, fixed(style_.z_low, 1), {bar_left - 30, h - 10}, 0.35);
  text(img, fixed(style_.z_high, 1) + " m", {bar_left + 104, h - 10}, 0.35);
  if (!style_.legend) return;
  std::vector<std::pair<std::string, cv::Scalar>> items = {{"cluster", box_colour(BoxKind::Cluster, 0)}};
  if (s.truth_known) {
    items.push_back({"detection, a person", box_colour(BoxKind::TruePositive, 0)});
    items.push_back({"detection, no person", box_colour(BoxKind::FalsePositive, 0)});
    items.push_back({"labelled person", box_colour(BoxKind::Truth, 0)});
  } else {
    items.push_back({"detection, P = 0.5 .. 1", box_colour(BoxKind::Detection, 0.75f)});
  }
  if (!s.tracks.empty()) items.push_back({"track: id, trail, 1 s ahead", track_colour(1)});
  int y = 20;
  for (const auto& [label, colour] : items) {
    cv::rectangle(img, {img.cols - 190, y - 9}, {img.cols - 178, y + 1}, colour, cv::FILLED);
    text(img, label, {img.cols - 172, y}, 0.4);
    y += 17;
  }
}

}  // namespace pnlidar::bev
