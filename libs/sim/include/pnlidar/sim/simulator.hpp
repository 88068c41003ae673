#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/sim/frame.hpp"
#include "pnlidar/sim/scenario.hpp"

namespace pnlidar::sim {

struct StaticObjectInfo {
  std::string name;
  PointClass point_class = PointClass::background;
};

// Renders the frames of one scenario. Frame k depends only on (scenario, seed, k): frames
// can be rendered in any order, any number of times, with bit-identical results.
class Simulator {
 public:
  // The scenario's layout_seed fixes the world (crowd paths, clothing); `seed` fixes the
  // sensor noise and the odometry noise.
  Simulator(Scenario scenario, std::uint64_t seed);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  std::size_t frame_count() const;
  double rate_hz() const;
  const Scenario& scenario() const;
  const SensorModel& sensor() const;

  // Index i describes points with static_object == i + 1.
  const std::vector<StaticObjectInfo>& static_objects() const;
  // Explicit people, then generated crowds; person i has ObjectTruth::id == i + 1. Trolleys
  // pushed by people get the ids after the last person.
  const std::vector<PersonSpec>& people() const;

  Pose true_pose(std::size_t frame_index) const;
  Pose odom_pose(std::size_t frame_index) const;

  // Fills `out`, reusing its buffers: once they have grown, rendering allocates nothing.
  // Throws std::out_of_range past frame_count().
  void render(std::size_t frame_index, Frame& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::sim
