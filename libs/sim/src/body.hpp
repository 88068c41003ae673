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
  // Idle fidgeting (IdleMotion::fidget): the upper body leaning forward, and each arm's
  // raise from 0 (hanging or resting) to 1 (a hand at the face: a phone, a gesture).
  double lean = 0.0;  // metres, forward
  double arm_raise[2] = {0.0, 0.0};  // left, right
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

// What people do while they wait: now and then they shift their weight, step, turn to look
// around, lean, and raise a hand. Each motion holds a value for a few seconds, then moves to a
// new one in about a second; all drawn from `seed` and the time slot, so any frame can be
// rendered alone. Changes the pose of a present, non-walking person only.
void fidget(const PersonSpec& person, std::uint64_t seed, double time, PersonPose& pose);

inline constexpr std::size_t kBodyPrimitives = 13;

// Appends the body parts (kBodyPrimitives of them).
void append_body(const PersonSpec& person, const PersonPose& pose, double time, double sway_phase,
                 const Clothing& clothing, std::vector<Primitive>& out);

// Where the chair of a sitting person stands, and the trolley of a pusher.
Placement chair_under(const PersonSpec& person);
Placement trolley_ahead(const PersonSpec& person, const PersonPose& pose);

}  // namespace pnlidar::sim::detail
