#include "pnlidar/clustering/rings.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pnlidar::clustering {

namespace {

double range_step(double vertical_resolution_deg, double delta_d) {
  // Inverse of eq. 2 for d* = delta_d: r = d* / (2 tan(Θ/2)).
  const double half = vertical_resolution_deg * std::numbers::pi / 360.0;
  return delta_d / (2.0 * std::tan(half));
}

}  // namespace

std::string RingLayout::problem(double theta_deg, double delta_d, double max_range) {
  if (!(theta_deg > 0.0 && theta_deg < 90.0)) return "vertical_resolution_deg must be in (0, 90)";
  if (!(delta_d > 0.0) || !std::isfinite(delta_d)) return "delta_d must be > 0";
  if (!(max_range > 0.0) || !std::isfinite(max_range)) return "max_range must be > 0";
  const double step = range_step(theta_deg, delta_d);
  if (!(step > 0.0) || !std::isfinite(step)) return "the ring step d*/(2 tan(Θ/2)) is not finite";
  if (std::floor(step) > max_range)
    return "the first ring's radius (" + std::to_string(static_cast<long long>(std::floor(step))) +
           " m) is beyond max_range: no ring is left";
  if (max_range / step > double(kMaxRings))
    return "more than " + std::to_string(kMaxRings) + " rings up to max_range";
  return {};
}

RingLayout::RingLayout(double theta_deg, double delta_d, double max_range) {
  if (std::string p = problem(theta_deg, delta_d, max_range); !p.empty()) throw std::invalid_argument(p);
  const double step = range_step(theta_deg, delta_d);
  for (std::size_t i = 1;; ++i) {
    const double r = std::floor(step * double(i));
    if (r > max_range) break;
    radius_.push_back(r);
    tolerance_.push_back(delta_d * double(i));
  }
  build_lookup();
}

RingLayout::RingLayout(std::vector<double> outer_radii, std::vector<double> tolerances)
    : radius_(std::move(outer_radii)), tolerance_(std::move(tolerances)) {
  if (radius_.size() != tolerance_.size() || radius_.empty())
    throw std::invalid_argument("one tolerance per ring, at least one ring");
  for (std::size_t i = 0; i < radius_.size(); ++i) {
    if (!(radius_[i] >= 0.0) || (i && radius_[i] < radius_[i - 1]))
      throw std::invalid_argument("ring radii must ascend");
    if (!(tolerance_[i] > 0.0)) throw std::invalid_argument("ring tolerances must be > 0");
  }
  build_lookup();
}

void RingLayout::build_lookup() {
  radius2_.clear();
  for (double r : radius_) radius2_.push_back(r * r);
  // guess_[m]: the first ring whose outer radius exceeds m metres. The answer for a range in
  // [m, m+1) is at most a step or two away from it; ring_of() settles it on r² exactly.
  const auto top = std::size_t(std::min(radius_.back(), 1e6)) + 1;
  guess_.resize(top + 1);
  std::size_t ring = 0;
  for (std::size_t m = 0; m <= top; ++m) {
    while (ring + 1 < radius_.size() && radius_[ring] <= double(m)) ++ring;
    guess_[m] = std::int32_t(ring);
  }
}

int RingLayout::ring_of(double r2) const {
  // The first ring whose R² >= r2, i.e. r2 in (R_{i-1}², R_i²].
  if (!(r2 > 0.0) || !(r2 <= radius2_.back())) return -1;
  const double r = std::sqrt(r2);
  std::size_t k = std::size_t(guess_[std::min(std::size_t(r), guess_.size() - 1)]);
  while (k > 0 && r2 <= radius2_[k - 1]) --k;
  while (r2 > radius2_[k]) ++k;  // ends: r2 <= the last R²
  return int(k);
}

void RingAssignment::assign(const CloudView& cloud, const RingLayout& layout, RangeMode mode) {
  const std::size_t n = cloud.size, rings = layout.size();
  ring_of_point.resize(n);
  r2.resize(n);
  begin.assign(rings + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    r2[i] = squared_range(cloud, i, mode);
    const int k = layout.ring_of(r2[i]);
    ring_of_point[i] = k;
    if (k >= 0) ++begin[std::size_t(k) + 1];
  }
  for (std::size_t k = 0; k < rings; ++k) begin[k + 1] += begin[k];
  items.resize(begin[rings]);
  // Fill with a moving cursor per ring; `begin` is restored afterwards.
  for (std::size_t i = 0; i < n; ++i)
    if (const int k = ring_of_point[i]; k >= 0) items[begin[std::size_t(k)]++] = std::uint32_t(i);
  for (std::size_t k = rings; k > 0; --k) begin[k] = begin[k - 1];
  begin[0] = 0;
}

}  // namespace pnlidar::clustering
