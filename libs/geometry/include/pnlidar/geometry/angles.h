#pragma once

// Angles wrapped into one turn. Header only.

#include <cmath>
#include <numbers>

namespace pnlidar::geometry {

// The angle in (-pi, pi]. Sums and differences of two wrapped angles are within one turn of
// that range, so the branches handle them exactly (Sterbenz) without the slower remainder.
inline double wrap_angle(double a) {
  constexpr double pi = std::numbers::pi;
  if (a > -pi && a <= pi) return a;
  if (a > pi && a <= 3 * pi) return a - 2 * pi;
  if (a <= -pi && a > -3 * pi) return a + 2 * pi;
  a = std::remainder(a, 2 * pi);
  return a <= -pi ? a + 2 * pi : a;
}

// How far apart two headings are, in [0, pi].
inline double angle_between(double a, double b) { return std::abs(wrap_angle(a - b)); }

}  // namespace pnlidar::geometry
