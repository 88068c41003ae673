#pragma once

#include <cstdint>
#include <vector>

#include "geometry.hpp"
#include "pnlidar/sim/scenario.hpp"

namespace pnlidar::sim::detail {

// Something people walk around: a static primitive's footprint, or a round keep-out zone
// (the stationary robot).
struct Obstacles {
  std::vector<const Primitive*> primitives;
  std::vector<Vec2> discs;
  double disc_radius = 0.0;

  double clearance(double x, double y) const;
};

// People for one crowd, drawn from `seed` only. Throws std::runtime_error when the area is
// too cluttered to place them.
std::vector<PersonSpec> generate_crowd(const CrowdSpec& crowd, std::size_t crowd_index,
                                       std::uint64_t seed, const Obstacles& obstacles);

}  // namespace pnlidar::sim::detail
