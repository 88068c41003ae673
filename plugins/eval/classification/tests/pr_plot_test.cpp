#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "pr_plot.h"

namespace pnlidar::eval {
namespace {

cv::Vec3b pixel(const cv::Mat& img, double recall, double precision) {
  auto p = pr_plot_pixel(recall, precision);
  return img.at<cv::Vec3b>(p[1], p[0]);
}

cv::Mat render(const PrPlotInput& in) {
  std::vector<unsigned char> png = render_pr_plot_png(in);
  return cv::imdecode(png, cv::IMREAD_COLOR);
}

TEST(PrPlot, AxesRunFromZeroToOneWithPrecisionUp) {
  auto origin = pr_plot_pixel(0, 0), top_right = pr_plot_pixel(1, 1);
  EXPECT_LT(origin[0], top_right[0]);
  EXPECT_GT(origin[1], top_right[1]);
  EXPECT_GT(origin[0], 0);
  EXPECT_LT(top_right[0], kPrPlotWidth);
  EXPECT_GT(top_right[1], 0);
  EXPECT_LT(origin[1], kPrPlotHeight);
}

TEST(PrPlot, DrawsTheApAreaTheCurveAndTheOperatingPoint) {
  PrPlotInput in;
  in.title = "score";
  in.points = {{0.25, 1.0, 0.9f}, {0.5, 2.0 / 3.0, 0.7f}, {0.75, 0.6, 0.5f}};
  in.ap = 17.0 / 30.0;
  in.f1 = 4.0 / 7.0;
  in.operating_recall = 0.5, in.operating_precision = 2.0 / 3.0;
  cv::Mat img = render(in);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, kPrPlotWidth);
  EXPECT_EQ(img.rows, kPrPlotHeight);

  const cv::Vec3b white(255, 255, 255);
  const cv::Vec3b area = pixel(img, 0.62, 0.33);  // under the interpolated precision (2/3 up to R .5, .6 to .75)
  EXPECT_NE(area, white);
  EXPECT_GT(area[0], area[2]);                    // bluish
  EXPECT_EQ(pixel(img, 0.87, 0.33), white);       // beyond the last recall reached
  EXPECT_EQ(pixel(img, 0.37, 0.93), white);       // above the envelope
  const cv::Vec3b op = pixel(img, 0.5, 2.0 / 3.0);
  EXPECT_GT(op[2], 180);                          // red
  EXPECT_LT(op[0], 90);
}

TEST(PrPlot, RendersWithoutPointsOrOperatingPoint) {
  PrPlotInput in;
  in.ap = std::nan("");
  in.f1 = std::nan("");
  in.operating_recall = std::nan(""), in.operating_precision = std::nan("");
  cv::Mat img = render(in);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, kPrPlotWidth);
  EXPECT_EQ(pixel(img, 0.12, 0.87), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace pnlidar::eval
