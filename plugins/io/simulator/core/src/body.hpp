#pragma once

#include <vector>

#include "furniture.hpp"
#include "geometry.hpp"
#include "path.hpp"
#include "pnlidar/sim/scenario.hpp"

// People as articulated bodies of capsules and ellipsoids, posed in closed form from time.
namespace pnlidar::sim::detail {

// Where a person is and what the body is doing at one instant.
struct PersonPose {
  bool present = false;
  Vec2 position;  // floor point under the pelvis
  Vec2 velocity;
  double heading = 0.0;
  double gait_phase = 0.0;      // radians; the left leg swings forward around phase 0
  double gait_amplitude = 0.0;  // 0 when not walking, ~1 at 1.3 m/s
};

// The surfaces of one person's body; `owner` is already set in each.
struct Clothing {
  Surface top;     // torso and arms
  Surface bottom;  // legs
  Surface head;
  Surface shoes;
};

// Walkers, children and trolley pushers follow a path; the others stay where they are.
bool walks(PersonKind kind);

PersonPose pose_person(const PersonSpec& person, const PathFollower& path, double time);

inline constexpr std::size_t kBodyPrimitives = 13;

// Appends the body parts (kBodyPrimitives of them).
void append_body(const PersonSpec& person, const PersonPose& pose, double time, double sway_phase,
                 const Clothing& clothing, std::vector<Primitive>& out);

// Where the chair of a sitting person stands, and the trolley of a pusher.
Placement chair_under(const PersonSpec& person);
Placement trolley_ahead(const PersonSpec& person, const PersonPose& pose);

}  // namespace pnlidar::sim::detail
