#pragma once

// How far an estimated pose is from the true one, frame after frame: the translation error on
// the floor and the heading error, summed for the mean and the RMSE and kept for percentiles.
// Framework-free, header only.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "pnlidar/geometry/angles.h"

namespace pnlidar::eval {

struct PoseErrorSummary {
  std::size_t frames = 0;
  double mean_m = 0, rmse_m = 0, median_m = 0, p95_m = 0, max_m = 0;
  double mean_yaw_rad = 0, max_yaw_rad = 0;
  double last_m = 0;  // the last frame's: how far the estimate ends from the truth
};

class PoseErrors {
 public:
  // One frame: estimated and true x, y (m) and heading (rad) in the same world frame.
  void add(double x, double y, double yaw, double true_x, double true_y, double true_yaw) {
    const double d = std::hypot(x - true_x, y - true_y);
    const double turn = geometry::angle_between(yaw, true_yaw);
    distances_.push_back(d);
    sum_ += d, sum_sq_ += d * d, yaw_sum_ += turn;
    yaw_max_ = std::max(yaw_max_, turn);
  }

  PoseErrorSummary summary() const {
    PoseErrorSummary s;
    s.frames = distances_.size();
    if (s.frames == 0) return s;
    const double n = double(s.frames);
    s.mean_m = sum_ / n, s.rmse_m = std::sqrt(sum_sq_ / n), s.last_m = distances_.back();
    s.mean_yaw_rad = yaw_sum_ / n, s.max_yaw_rad = yaw_max_;
    std::vector<double> sorted = distances_;
    std::sort(sorted.begin(), sorted.end());
    auto at = [&](double q) { return sorted[std::min(sorted.size() - 1, std::size_t(q * double(sorted.size() - 1) + 0.5))]; };
    s.median_m = at(0.5), s.p95_m = at(0.95), s.max_m = sorted.back();
    return s;
  }

 private:
  std::vector<double> distances_;
  double sum_ = 0, sum_sq_ = 0, yaw_sum_ = 0, yaw_max_ = 0;
};

}  // namespace pnlidar::eval
