#include "furniture.hpp"

#include <algorithm>
#include <cmath>

namespace pnlidar::sim::detail {

Vector3 Placement::world(double x, double y, double z) const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {at.x + c * x - s * y, at.y + s * x + c * y, base_z + z};
}

namespace {

void append_local_box(const Placement& place, double x, double y, double z, double half_x,
                      double half_y, double half_z, const Surface& surface,
                      std::vector<Primitive>& out) {
  out.push_back(make_box(place.world(x, y, z), {half_x, half_y, half_z}, place.yaw, surface));
}

void append_local_post(const Placement& place, double x, double y, double bottom, double top,
                       double radius, const Surface& surface, std::vector<Primitive>& out) {
  const Vector3 foot = place.world(x, y, bottom);
  out.push_back(make_cylinder(foot.x(), foot.y(), foot.z(), top - bottom, radius, surface));
}

void append_four_legs(const Placement& place, double half_x, double half_y, double top,
                      double radius, const Surface& surface, std::vector<Primitive>& out) {
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      append_local_post(place, sx * half_x, sy * half_y, 0.0, top, radius, surface, out);
    }
  }
}

}  // namespace

void append_table(const Placement& place, double length, double width, double height,
                  const Surface& surface, std::vector<Primitive>& out) {
  constexpr double kTop = 0.04;
  append_local_box(place, 0.0, 0.0, height - 0.5 * kTop, 0.5 * length, 0.5 * width, 0.5 * kTop,
                   surface, out);
  const double inset = std::min(0.06, 0.25 * std::min(length, width));
  append_four_legs(place, 0.5 * length - inset, 0.5 * width - inset, height - kTop, 0.025,
                   surface, out);
}

void append_round_table(const Placement& place, double radius, double height,
                        const Surface& surface, std::vector<Primitive>& out) {
  constexpr double kTop = 0.04;
  constexpr double kBase = 0.03;
  const Vector3 centre = place.world(0.0, 0.0, 0.0);
  out.push_back(make_cylinder(centre.x(), centre.y(), place.base_z + height - kTop, kTop, radius,
                              surface));
  out.push_back(make_cylinder(centre.x(), centre.y(), place.base_z + kBase, height - kTop - kBase,
                              0.04, surface));
  out.push_back(make_cylinder(centre.x(), centre.y(), place.base_z, kBase,
                              std::min(0.3, 0.6 * radius), surface));
}

void append_chair(const Placement& place, double seat_height, const Surface& surface,
                  std::vector<Primitive>& out) {
  constexpr double kHalfSeat = 0.22;
  constexpr double kSeat = 0.03;
  append_local_box(place, 0.0, 0.0, seat_height - 0.5 * kSeat, kHalfSeat, kHalfSeat, 0.5 * kSeat,
                   surface, out);
  append_local_box(place, -kHalfSeat + 0.015, 0.0, seat_height + 0.24, 0.015, kHalfSeat - 0.01,
                   0.2, surface, out);
  append_four_legs(place, kHalfSeat - 0.03, kHalfSeat - 0.03, seat_height - kSeat, 0.015,
                   surface, out);
}

void append_bench(const Placement& place, double length, double width, double height,
                  const Surface& surface, std::vector<Primitive>& out) {
  constexpr double kSeat = 0.06;
  append_local_box(place, 0.0, 0.0, height - 0.5 * kSeat, 0.5 * length, 0.5 * width, 0.5 * kSeat,
                   surface, out);
  const double support_height = height - kSeat;
  for (double side : {-1.0, 1.0}) {
    append_local_box(place, side * (0.5 * length - 0.12), 0.0, 0.5 * support_height, 0.04,
                     0.5 * width - 0.03, 0.5 * support_height, surface, out);
  }
}

void append_plant(const Placement& place, double radius, double height, const Surface& pot,
                  const Surface& foliage, std::vector<Primitive>& out) {
  const double pot_height = std::min(0.45, 0.4 * height);
  const Vector3 centre = place.world(0.0, 0.0, 0.0);
  out.push_back(make_cylinder(centre.x(), centre.y(), place.base_z, pot_height, 0.6 * radius, pot));
  // The foliage sits a little into the pot so that no beam slips between them.
  const double half_height = 0.5 * (height - pot_height) + 0.05;
  out.push_back(make_ellipsoid(place.world(0.0, 0.0, height - half_height),
                               {radius, radius, half_height}, place.yaw, foliage));
}

void append_trolley(const Placement& place, const Surface& basket, const Surface& frame,
                    std::vector<Primitive>& out) {
  append_local_box(place, 0.0, 0.0, 0.70, 0.40, 0.26, 0.20, basket, out);
  append_local_box(place, 0.0, 0.0, 0.20, 0.38, 0.24, 0.015, basket, out);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      out.push_back(make_capsule(place.world(sx * 0.37, sy * 0.23, 0.05),
                                 place.world(sx * 0.37, sy * 0.23, 0.90), 0.012, frame));
    }
  }
  out.push_back(make_capsule(place.world(-kTrolleyHandleX, -0.25, kTrolleyHandleZ),
                             place.world(-kTrolleyHandleX, 0.25, kTrolleyHandleZ), 0.016, frame));
}

}  // namespace pnlidar::sim::detail
