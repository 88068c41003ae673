#include "pnlidar/scoring/precision_recall.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pnlidar::eval {

PrCurve precision_recall(std::span<const RankedDetection> detections, std::uint64_t positives) {
  PrCurve curve;
  curve.positives = positives;
  if (positives == 0) {
    curve.ap = std::numeric_limits<double>::quiet_NaN();
    return curve;
  }
  std::vector<std::uint32_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return detections[a].score > detections[b].score; });

  std::uint64_t tp = 0, fp = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const RankedDetection& d = detections[order[i]];
    (d.true_positive ? tp : fp) += 1;
    const bool last_of_tie = i + 1 == order.size() || detections[order[i + 1]].score != d.score;
    if (!last_of_tie) continue;
    curve.points.push_back({double(tp) / double(positives), double(tp) / double(tp + fp), d.score});
  }
  curve.ap = average_precision(curve.points);
  return curve;
}

double average_precision(std::span<const PrPoint> points) {
  double area = 0, best_to_the_right = 0;
  // Walking from the lowest threshold up keeps the running maximum of precision, which is
  // the interpolated precision at each point.
  for (std::size_t i = points.size(); i-- > 0;) {
    best_to_the_right = std::max(best_to_the_right, points[i].precision);
    const double previous_recall = i == 0 ? 0.0 : points[i - 1].recall;
    area += (points[i].recall - previous_recall) * best_to_the_right;
  }
  return area;
}

std::string pr_csv(const PrCurve& curve) {
  std::string out = "recall,precision,threshold\n";
  for (const PrPoint& p : curve.points)
    out += fmt::format("{:.6f},{:.6f},{:.6g}\n", p.recall, p.precision, p.threshold);
  return out;
}

}  // namespace pnlidar::eval
