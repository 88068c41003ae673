#pragma once

// Draws a Scene as a square bird's-eye image, north (world +y) up, centred on the sensor:
// range rings, points coloured by height (turbo scale), cluster and detection boxes, labelled
// people, tracks with their id, trail and a velocity arrow (one second ahead), the sensor and
// its path, and on top a scale bar, a legend and the frame's number and time. Deterministic:
// the same scene gives the same pixels.

#include <opencv2/core.hpp>

#include "bev_scene.h"

namespace pnlidar::bev {

class BevRenderer {
 public:
  explicit BevRenderer(Style style = {});
  const Style& style() const { return style_; }

  // Into `image` (resized to style.size_px square, 8-bit BGR); reuses its buffer.
  void render(const Scene& scene, cv::Mat& image) const;
  // The pixel of world point p when the view is centred on `centre`.
  cv::Point pixel(const Xy& p, const Xy& centre) const;

 private:
  void draw_points(const Scene& s, cv::Mat& img) const;
  void draw_boxes(const Scene& s, cv::Mat& img) const;
  void draw_tracks(const Scene& s, cv::Mat& img) const;
  void draw_sensor(const Scene& s, cv::Mat& img) const;
  void draw_rings(const Scene& s, cv::Mat& img) const;
  void draw_annotations(const Scene& s, cv::Mat& img) const;

  Style style_;
  double scale_ = 1;    // pixels per metre
  cv::Mat height_lut_;  // 256 colours, low to high
};

// The colour of a box of this kind (and of P(human) for detections), BGR.
cv::Scalar box_colour(BoxKind kind, float probability);
// A stable colour per track id.
cv::Scalar track_colour(std::int64_t id);

}  // namespace pnlidar::bev
