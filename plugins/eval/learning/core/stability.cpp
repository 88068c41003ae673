#include "stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pnlidar::eval {

namespace {

double ratio(std::uint64_t num, std::uint64_t den) {
  return den ? double(num) / double(den) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

ExpertRates expert_rates(const ExpertCounts& c) {
  return {ratio(c.p_true, c.p_true + c.p_false), ratio(c.p_recalled, c.beta), ratio(c.n_true, c.n_true + c.n_false),
          ratio(c.n_recalled, c.alpha)};
}

std::optional<std::array<double, 4>> stability_matrix(const ExpertRates& r) {
  const double rates[4] = {r.p_precision, r.p_recall, r.n_precision, r.n_recall};
  for (double v : rates)
    if (!std::isfinite(v)) return std::nullopt;
  if (r.p_precision <= 0 || r.n_precision <= 0) return std::nullopt;
  return std::array<double, 4>{1 - r.n_recall, (1 - r.p_precision) / r.p_precision * r.p_recall,
                               (1 - r.n_precision) / r.n_precision * r.n_recall, 1 - r.p_recall};
}

double Eigenvalues::spectral_radius() const {
  if (is_complex()) return std::hypot(lambda1, imaginary);
  return std::max(std::abs(lambda1), std::abs(lambda2));
}

Eigenvalues eigenvalues_2x2(const std::array<double, 4>& m) {
  const double a = m[0], b = m[1], c = m[2], d = m[3];
  const double mean = 0.5 * (a + d), half_gap = 0.5 * (a - d);
  // ((a - d) / 2)^2 + bc rather than tr^2 / 4 - det: no cancellation when the diagonal
  // dominates, which is the usual case here (small off-diagonal terms).
  const double disc = half_gap * half_gap + b * c;
  Eigenvalues e;
  if (disc < 0) {
    e.lambda1 = e.lambda2 = mean;
    e.imaginary = std::sqrt(-disc);
    return e;
  }
  const double root = std::sqrt(disc);
  const double towards_a = a >= d ? root : -root;
  e.lambda1 = mean + towards_a;
  e.lambda2 = mean - towards_a;
  return e;
}

}  // namespace pnlidar::eval
