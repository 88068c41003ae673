#pragma once

// Drawing a precision-recall curve as a PNG, with OpenCV (kept out of this header).

#include <array>
#include <string>
#include <vector>

#include "pnlidar/scoring/precision_recall.h"

namespace pnlidar::eval {

struct PrPlotInput {
  std::string title;            // e.g. the evaluator's name
  std::vector<PrPoint> points;  // as precision_recall() returns them
  double ap = 0;                // NaN shows as "n/a"
  double f1 = 0;
  // The classifier's own decision threshold and where it sits (NaN recall: not drawn).
  double operating_recall = 0, operating_precision = 0;
  double threshold = 0.5;
};

inline constexpr int kPrPlotWidth = 720;
inline constexpr int kPrPlotHeight = 560;

// The pixel (column, row) of a (recall, precision) pair, both in [0, 1].
std::array<int, 2> pr_plot_pixel(double recall, double precision);

// A kPrPlotWidth x kPrPlotHeight colour image, PNG-encoded: axes 0..1 with ticks, labels
// and grid, the area whose size is the AP shaded, the raw curve, the operating point.
std::vector<unsigned char> render_pr_plot_png(const PrPlotInput& in);

}  // namespace pnlidar::eval
