#pragma once

#include <vector>

#include "geometry.hpp"
#include "pnlidar/sim/types.hpp"

// Composite objects built from primitives, each placed by the centre of its footprint on the
// floor and a yaw (local x = the direction it faces).
namespace pnlidar::sim::detail {

struct Placement {
  Vec2 at;
  double yaw = 0.0;
  double base_z = 0.0;

  Vector3 world(double x, double y, double z) const;
};

void append_table(const Placement& place, double length, double width, double height,
                  const Surface& surface, std::vector<Primitive>& out);
void append_round_table(const Placement& place, double radius, double height,
                        const Surface& surface, std::vector<Primitive>& out);
// `seat_height` is the top of the seat; the back rest is behind (local -x).
void append_chair(const Placement& place, double seat_height, const Surface& surface,
                  std::vector<Primitive>& out);
void append_bench(const Placement& place, double length, double width, double height,
                  const Surface& surface, std::vector<Primitive>& out);
void append_plant(const Placement& place, double radius, double height, const Surface& pot,
                  const Surface& foliage, std::vector<Primitive>& out);
// A shopping/luggage trolley pushed towards local +x; its handle is at local x = -kTrolleyHandleX.
void append_trolley(const Placement& place, const Surface& basket, const Surface& frame,
                    std::vector<Primitive>& out);
inline constexpr double kTrolleyHandleX = 0.46;
inline constexpr std::size_t kTrolleyPrimitives = 7;
inline constexpr double kTrolleyHandleZ = 1.0;

}  // namespace pnlidar::sim::detail
