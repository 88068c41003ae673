// The bird's-eye renderer: where things land, what colour they get, and that the same scene
// gives the same picture.

#include <gtest/gtest.h>

#include <cmath>

#include "core/bev_renderer.h"
#include "core/placement.h"

namespace pnlidar::bev {
namespace {

Style small_view() {
  Style s;
  s.size_px = 200;
  s.range_m = 10;  // 10 px a metre
  s.legend = false;
  s.ring_step_m = 0;
  return s;
}

cv::Vec3b at(const cv::Mat& img, cv::Point p) { return img.at<cv::Vec3b>(p.y, p.x); }

TEST(BevRenderer, CentresTheViewOnTheSensorWithNorthUp) {
  const BevRenderer r(small_view());
  EXPECT_EQ(r.pixel({3, 4}, {3, 4}), cv::Point(100, 100));
  EXPECT_EQ(r.pixel({8, 4}, {3, 4}), cv::Point(150, 100));  // 5 m east: right
  EXPECT_EQ(r.pixel({3, 6}, {3, 4}), cv::Point(100, 80));   // 2 m north: up
}

TEST(BevRenderer, ColoursPointsByHeightAndSkipsWhatIsOutOfViewOrNotFinite) {
  Scene s;
  s.sensor = {0, 0};
  s.points = {{2, 0, -1.0f}, {0, 2, 1.5f}, {500, 0, 0}, {NAN, 0, 0}, {-3, -3, INFINITY}};
  const BevRenderer r(small_view());
  cv::Mat img;
  r.render(s, img);
  ASSERT_EQ(img.size(), cv::Size(200, 200));
  const cv::Vec3b low = at(img, {120, 100}), high = at(img, {100, 80}), empty = at(img, {150, 150});
  EXPECT_NE(low, empty);
  EXPECT_NE(high, empty);
  EXPECT_NE(low, high);  // the bottom and the top of the scale
  EXPECT_EQ(at(img, {70, 130}), empty);  // the point at infinite height is not drawn
}

TEST(BevRenderer, DrawsBoxesInTheirKindsColourAndTracksWithTheirOwn) {
  Scene s;
  s.sensor = {0, 0};
  s.truth_known = true;
  s.boxes.push_back({{Xy{2, 2}, Xy{4, 2}, Xy{4, 4}, Xy{2, 4}}, BoxKind::TruePositive, 0.9f});
  s.boxes.push_back({{Xy{-4, -4}, Xy{-2, -4}, Xy{-2, -2}, Xy{-4, -2}}, BoxKind::FalsePositive, 0.7f});
  SceneTrack t;
  t.id = 7;
  t.trail = {{-6, 5}, {-5, 5}};
  t.velocity = {1, 0};
  s.tracks.push_back(t);
  const BevRenderer r(small_view());
  cv::Mat img;
  r.render(s, img);
  auto same = [](const cv::Vec3b& a, const cv::Scalar& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 40;
  };
  // The left edge of each box, half way up.
  EXPECT_TRUE(same(at(img, r.pixel({2, 3}, s.sensor)), box_colour(BoxKind::TruePositive, 0)));
  EXPECT_TRUE(same(at(img, r.pixel({-4, -3}, s.sensor)), box_colour(BoxKind::FalsePositive, 0)));
  EXPECT_TRUE(same(at(img, r.pixel({-5, 5}, s.sensor)), track_colour(7)));
  EXPECT_NE(track_colour(7), track_colour(8));
  // A jump of 6 m between two points of a trail (an identity handed over) is not drawn.
  Scene jump;
  SceneTrack j;
  j.id = 7;
  j.trail = {{-6, -6}, {0, -6}};
  jump.tracks.push_back(j);
  r.render(jump, img);
  EXPECT_FALSE(same(at(img, r.pixel({-3, -6}, jump.sensor)), track_colour(7)));
}

TEST(BevRenderer, TheSameSceneGivesTheSamePixels) {
  Scene s;
  s.sensor = {1, 1};
  s.sensor_yaw = 0.5;
  s.sensor_path = {{0, 0}, {0.5, 0.5}, {1, 1}};
  for (int i = 0; i < 500; ++i) s.points.push_back({float(i % 20) - 9, float(i / 20) - 12, float(i % 7) * 0.3f - 1});
  s.title = "test";
  Style style = small_view();
  style.legend = true;
  const BevRenderer r(style);
  cv::Mat a, b;
  r.render(s, a);
  r.render(s, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(Placement, PlacesSensorFramePointsInTheWorldAndMeasuresOverlap) {
  const Placement p(10, 20, 1.5, 0, 0, M_PI / 2);  // facing north
  const Xy ahead = p.apply(2, 0, 0);
  EXPECT_NEAR(ahead.x, 10, 1e-9);
  EXPECT_NEAR(ahead.y, 22, 1e-9);
  const float lo[3] = {0, 0, 0}, hi[3] = {1, 1, 2}, lo2[3] = {0.5f, 0, 0}, hi2[3] = {1.5f, 1, 2};
  EXPECT_NEAR(box_iou(lo, hi, lo, hi), 1.0, 1e-12);
  EXPECT_NEAR(box_iou(lo, hi, lo2, hi2), 1.0 / 3.0, 1e-6);
  const float far_lo[3] = {5, 5, 5}, far_hi[3] = {6, 6, 6};
  EXPECT_EQ(box_iou(lo, hi, far_lo, far_hi), 0.0);
}

}  // namespace
}  // namespace pnlidar::bev
