#include "pr_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace pnlidar::eval {

namespace {

constexpr int kLeft = 80, kRight = 30, kTop = 78, kBottom = 64;
constexpr int kPlotW = kPrPlotWidth - kLeft - kRight, kPlotH = kPrPlotHeight - kTop - kBottom;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar kBackground(255, 255, 255), kInk(30, 30, 30), kGrid(214, 214, 214);
const cv::Scalar kArea(250, 226, 204), kCurve(170, 80, 20), kOperating(40, 40, 220);

cv::Point px(double recall, double precision) {
  auto p = pr_plot_pixel(recall, precision);
  return {p[0], p[1]};
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void text_centred(cv::Mat& img, const std::string& s, cv::Point centre, double scale, int thickness = 1) {
  int baseline = 0;
  cv::Size size = cv::getTextSize(s, kFont, scale, thickness, &baseline);
  cv::putText(img, s, {centre.x - size.width / 2, centre.y + size.height / 2}, kFont, scale, kInk, thickness,
              cv::LINE_AA);
}

void draw_axes(cv::Mat& img) {
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    cv::line(img, px(v, 0), px(v, 1), kGrid, 1);
    cv::line(img, px(0, v), px(1, v), kGrid, 1);
    const int tick = i % 2 == 0 ? 7 : 4;
    cv::line(img, px(v, 0), px(v, 0) + cv::Point(0, tick), kInk, 1);
    cv::line(img, px(0, v), px(0, v) - cv::Point(tick, 0), kInk, 1);
    if (i % 2 == 0) {
      text_centred(img, fixed(v, 1), px(v, 0) + cv::Point(0, 20), 0.45);
      text_centred(img, fixed(v, 1), px(0, v) - cv::Point(28, 0), 0.45);
    }
  }
  cv::rectangle(img, px(0, 1), px(1, 0), kInk, 1);
  text_centred(img, "recall", {kLeft + kPlotW / 2, kPrPlotHeight - 18}, 0.6);
  // OpenCV draws text horizontally only: write the y label into a strip and turn it.
  cv::Mat strip(28, kPlotH, img.type(), kBackground);
  text_centred(strip, "precision", {kPlotH / 2, 14}, 0.6);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  turned.copyTo(img(cv::Rect(6, kTop, turned.cols, turned.rows)));
}

void draw_legend(cv::Mat& img, int y) {
  int x = kLeft;
  cv::rectangle(img, {x, y - 6}, {x + 22, y + 6}, kArea, cv::FILLED);
  cv::putText(img, "interpolated, area = AP", {x + 30, y + 5}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  x += 250;
  cv::line(img, {x, y}, {x + 22, y}, kCurve, 2, cv::LINE_AA);
  cv::putText(img, "precision-recall", {x + 30, y + 5}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  x += 180;
  cv::circle(img, {x + 11, y}, 5, kOperating, cv::FILLED, cv::LINE_AA);
  cv::putText(img, "at the threshold", {x + 30, y + 5}, kFont, 0.45, kInk, 1, cv::LINE_AA);
}

// The interpolated envelope, precision made monotone from the right and held over each
// recall step: its area is the AP.
void draw_ap_area(cv::Mat& img, const std::vector<PrPoint>& points) {
  if (points.empty()) return;
  std::vector<double> best(points.size());
  double running = 0;
  for (std::size_t i = points.size(); i-- > 0;) best[i] = running = std::max(running, points[i].precision);
  std::vector<cv::Point> area{px(0, 0)};
  double previous_recall = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    area.push_back(px(previous_recall, best[i]));
    area.push_back(px(points[i].recall, best[i]));
    previous_recall = points[i].recall;
  }
  area.push_back(px(previous_recall, 0));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{area}, kArea, cv::LINE_8);
}

void draw_curve(cv::Mat& img, const std::vector<PrPoint>& points) {
  if (points.empty()) {
    text_centred(img, "no scored candidates", {kLeft + kPlotW / 2, kTop + kPlotH / 2}, 0.6);
    return;
  }
  std::vector<cv::Point> line;
  for (const PrPoint& p : points) line.push_back(px(p.recall, p.precision));
  if (line.size() == 1) cv::circle(img, line[0], 3, kCurve, cv::FILLED, cv::LINE_AA);
  cv::polylines(img, line, false, kCurve, 2, cv::LINE_AA);
}

}  // namespace

std::array<int, 2> pr_plot_pixel(double recall, double precision) {
  recall = std::clamp(recall, 0.0, 1.0), precision = std::clamp(precision, 0.0, 1.0);
  return {kLeft + int(std::lround(recall * kPlotW)), kTop + int(std::lround((1.0 - precision) * kPlotH))};
}

std::vector<unsigned char> render_pr_plot_png(const PrPlotInput& in) {
  cv::Mat img(kPrPlotHeight, kPrPlotWidth, CV_8UC3, kBackground);
  draw_ap_area(img, in.points);  // first, so that the grid shows over it
  draw_axes(img);
  draw_curve(img, in.points);

  std::string title = in.title.empty() ? std::string("precision-recall") : in.title;
  title += "   AP " + fixed(in.ap, 3) + "   F1 " + fixed(in.f1, 3);
  text_centred(img, title, {kPrPlotWidth / 2, 22}, 0.65, 2);
  draw_legend(img, 52);

  if (std::isfinite(in.operating_recall) && std::isfinite(in.operating_precision)) {
    const cv::Point at = px(in.operating_recall, in.operating_precision);
    cv::circle(img, at, 7, kOperating, cv::FILLED, cv::LINE_AA);
    cv::circle(img, at, 7, kInk, 1, cv::LINE_AA);
    const std::string label = "p > " + fixed(in.threshold, 2) + ": P " + fixed(in.operating_precision, 2) +
                              ", R " + fixed(in.operating_recall, 2);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, kFont, 0.45, 1, &baseline);
    // Above and right of the point, where a falling curve leaves space; when that would
    // leave the plot, below and left of it, over the shading.
    int x = at.x + 12, y = at.y - 12;
    if (x + size.width > kLeft + kPlotW - 4) x = std::max(kLeft + 4, at.x - 12 - size.width), y = at.y + 24;
    if (y - size.height < kTop + 4) y = at.y + 24;
    if (y > kTop + kPlotH - 4) y = at.y - 12;
    cv::putText(img, label, {x, y}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  }

  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("OpenCV could not encode the PR plot as PNG");
  return png;
}

}  // namespace pnlidar::eval
