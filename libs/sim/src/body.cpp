#include "body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pnlidar/sim/rng.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// Segment lengths and radii as fractions of stature (after Drillis & Contini); children get a
// relatively larger head.
struct Proportions {
  double height;
  double head_radius;
  double head_z;
  double neck_radius;
  double shoulder_z;
  double shoulder_half_width;
  double hip_z;
  double hip_half_width;
  double thigh_length;
  double shank_length;
  double ankle_z;
  double upper_arm_length;
  double forearm_length;
  double thigh_radius;
  double shank_radius;
  double upper_arm_radius;
  double forearm_radius;
  double foot_radius;
  double torso_depth;  // semi-axes of the torso ellipsoid
  double torso_width;
  double torso_half_height;
  double torso_centre_z;
};

Proportions proportions(double h) {
  Proportions p{};
  p.height = h;
  p.head_radius = 0.057 * h + 0.03 * std::clamp((1.6 - h) / 0.6, 0.0, 1.0);
  p.head_z = h - p.head_radius;
  p.neck_radius = 0.028 * h;
  p.shoulder_z = std::min(0.818 * h, h - 2.0 * p.head_radius - 0.03 * h);
  p.shoulder_half_width = 0.11 * h;
  p.hip_z = 0.52 * h;
  p.hip_half_width = 0.05 * h;
  p.ankle_z = 0.045 * h;
  p.thigh_length = 0.245 * h;
  p.shank_length = p.hip_z - p.ankle_z - p.thigh_length;
  p.upper_arm_length = 0.186 * h;
  p.forearm_length = 0.21 * h;
  p.thigh_radius = 0.036 * h;
  p.shank_radius = 0.025 * h;
  p.upper_arm_radius = 0.022 * h;
  p.forearm_radius = 0.018 * h;
  p.foot_radius = 0.02 * h;
  p.torso_depth = 0.07 * h;
  p.torso_width = 0.115 * h;
  const double torso_top = p.shoulder_z + 0.03 * h;
  const double torso_bottom = p.hip_z - 0.03 * h;
  p.torso_half_height = 0.5 * (torso_top - torso_bottom);
  p.torso_centre_z = 0.5 * (torso_top + torso_bottom);
  return p;
}

// Arm angles (radians forward of hanging straight down) that put a pusher's hands on the
// trolley handle.
constexpr double kPushUpperArm = 0.55;
constexpr double kPushForearm = 1.25;

double push_reach(const Proportions& p) {
  return p.upper_arm_length * std::sin(kPushUpperArm) + p.forearm_length * std::sin(kPushForearm);
}

double stride_length(const PersonSpec& person) {
  return person.height * (0.45 + 0.25 * person.path.speed);
}

// Body frame: origin on the floor under the pelvis, x forward, y left, z up.
class Poser {
 public:
  Poser(const PersonPose& pose, std::vector<Primitive>& out)
      : pose_(pose), cos_(std::cos(pose.heading)), sin_(std::sin(pose.heading)), out_(out) {}

  Vector3 world(const Vector3& b) const {
    return {pose_.position.x + cos_ * b.x() - sin_ * b.y(),
            pose_.position.y + sin_ * b.x() + cos_ * b.y(), b.z()};
  }
  void limb(const Vector3& a, const Vector3& b, double radius, const Surface& surface) {
    out_.push_back(make_capsule(world(a), world(b), radius, surface));
  }
  void sphere(const Vector3& centre, double radius, const Surface& surface) {
    out_.push_back(make_sphere(world(centre), radius, surface));
  }
  void ellipsoid(const Vector3& centre, const Vector3& semi_axes, const Surface& surface) {
    out_.push_back(make_ellipsoid(world(centre), semi_axes, pose_.heading, surface));
  }

 private:
  const PersonPose& pose_;
  double cos_;
  double sin_;
  std::vector<Primitive>& out_;
};

Vector3 along(double length, double angle_forward, double lateral) {
  return {length * std::sin(angle_forward), lateral, -length * std::cos(angle_forward)};
}

}  // namespace

bool walks(PersonKind kind) {
  return kind == PersonKind::walker || kind == PersonKind::child ||
         kind == PersonKind::trolley_pusher;
}

PersonPose pose_person(const PersonSpec& person, const PathFollower& path, double time) {
  PersonPose pose;
  if (time < person.start_time || time >= person.end_time) return pose;
  pose.present = true;
  if (!walks(person.kind) || path.empty()) {
    pose.position = walks(person.kind) && !person.path.waypoints.empty()
                        ? person.path.waypoints.front()
                        : person.at;
    pose.heading = person.heading;
    return pose;
  }
  const double travelled = person.path.start_offset + person.path.speed * (time - person.start_time);
  const PathFollower::Sample sample = path.at(travelled);
  pose.heading = sample.heading;
  pose.position = {sample.position.x - person.lateral_offset * std::sin(sample.heading),
                   sample.position.y + person.lateral_offset * std::cos(sample.heading)};
  if (!sample.stopped) {
    pose.velocity = {person.path.speed * sample.direction.x, person.path.speed * sample.direction.y};
    pose.gait_phase = 2.0 * kPi * travelled / stride_length(person);
    pose.gait_amplitude = std::clamp(person.path.speed / 1.3, 0.4, 1.2);
  }
  return pose;
}

namespace {

// A value that holds for a slot of `period` seconds, then eases to the next slot's value over
// `transition` seconds. `draw(u)` maps a uniform number to a value. Slots start at a
// per-motion offset, so the motions of one person do not change together.
template <typename Draw>
double held_value(std::uint64_t seed, std::uint64_t motion, double time, double period, double transition,
                  Draw draw) {
  const std::uint64_t stream = derive_seed(seed, motion);
  const double shifted = time + period * SplitMix64(stream).uniform(0.0, 1.0);
  const double slot = std::floor(shifted / period);
  const auto value_of = [&](double k) {
    SplitMix64 rng(derive_seed(stream, static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + (1LL << 40))));
    return draw(rng.uniform(0.0, 1.0));
  };
  const double into = shifted - slot * period;
  const double now = value_of(slot);
  if (into >= transition) return now;
  const double before = value_of(slot - 1.0);
  const double x = into / transition;
  return before + (now - before) * x * x * (3.0 - 2.0 * x);
}

}  // namespace

void fidget(const PersonSpec& person, std::uint64_t seed, double time, PersonPose& pose) {
  if (!pose.present || walks(person.kind)) return;
  const bool sitting = person.kind == PersonKind::sitting;
  const auto symmetric = [](double amplitude) { return [amplitude](double u) { return amplitude * (2.0 * u - 1.0); }; };
  // Turning to look around, or towards someone; seated people turn less.
  pose.heading += held_value(seed, 1, time, 9.0, 1.2, symmetric(sitting ? 0.18 : 0.6));
  pose.lean = held_value(seed, 2, time, 8.0, 1.0, [&](double u) { return sitting ? -0.04 + 0.14 * u : -0.02 + 0.06 * u; });
  for (int side = 0; side < 2; ++side)
    pose.arm_raise[side] = held_value(seed, 3 + std::uint64_t(side), time, 6.0 + side, 0.7,
                                      [](double u) { return u < 0.7 ? 0.0 : 0.4 + 0.6 * (u - 0.7) / 0.3; });
  if (sitting) return;
  // Weight from one foot to the other, and now and then a step to another spot nearby.
  const double lateral = held_value(seed, 5, time, 5.0, 0.9, symmetric(0.05));
  const double step_x = held_value(seed, 6, time, 20.0, 1.5, symmetric(0.15));
  const double step_y = held_value(seed, 7, time, 23.0, 1.5, symmetric(0.15));
  pose.position.x += step_x - lateral * std::sin(pose.heading);
  pose.position.y += step_y + lateral * std::cos(pose.heading);
}

void append_body(const PersonSpec& person, const PersonPose& pose, double time, double sway_phase,
                 const Clothing& clothing, std::vector<Primitive>& out) {
  const Proportions p = proportions(person.height);
  const double h = person.height;
  const bool sitting = person.kind == PersonKind::sitting;
  const bool pushing = person.kind == PersonKind::trolley_pusher;
  const double m = pose.gait_amplitude;
  const double phase = pose.gait_phase;
  Poser body(pose, out);

  // Still people sway a little; walkers dip at double support and lean into the walk.
  double sway_x = 0.0;
  double sway_y = 0.0;
  if (m == 0.0) {
    const double scale = sitting ? 0.4 : 1.0;
    sway_x = scale * 0.012 * std::sin(2.0 * kPi * 0.23 * time + sway_phase);
    sway_y = scale * 0.018 * std::sin(2.0 * kPi * 0.17 * time + 1.7 * sway_phase);
  }
  const double hip_z = sitting ? person.seat_height + p.thigh_radius
                               : p.hip_z - 0.024 * h * m * (0.5 - 0.5 * std::cos(2.0 * phase));
  const Vector3 upper{0.012 * h * m + sway_x + pose.lean, sway_y, hip_z - p.hip_z};

  body.ellipsoid(Vector3(0.0, 0.0, p.torso_centre_z) + upper,
                 {p.torso_depth, p.torso_width, p.torso_half_height}, clothing.top);
  body.limb(Vector3(0.0, 0.0, p.shoulder_z) + upper,
            Vector3(0.0, 0.0, p.head_z - 0.5 * p.head_radius) + upper, p.neck_radius, clothing.head);
  body.sphere(Vector3(0.008 * h * m, 0.0, p.head_z) + upper, p.head_radius, clothing.head);

  for (const double side : {1.0, -1.0}) {  // left, right
    const double leg_phase = phase + (side > 0.0 ? 0.0 : kPi);
    const Vector3 hip{0.0, side * p.hip_half_width, hip_z};
    Vector3 knee;
    Vector3 ankle;
    if (sitting) {
      knee = hip + Vector3(p.thigh_length, 0.0, 0.0);
      const double fall = knee.z() - p.ankle_z;
      // Feet on the floor when the seat is low enough, dangling otherwise (children).
      const double reach = fall < p.shank_length ? std::sqrt(p.shank_length * p.shank_length - fall * fall) : 0.0;
      ankle = knee + Vector3(reach, 0.0, -std::min(fall, p.shank_length));
    } else {
      const double thigh_angle = 0.38 * m * std::sin(leg_phase);
      const double swing = std::max(0.0, std::cos(leg_phase));
      const double knee_flex = 0.08 + 0.95 * m * swing * swing;
      knee = hip + along(p.thigh_length, thigh_angle, 0.0);
      ankle = knee + along(p.shank_length, thigh_angle - knee_flex, 0.0);
    }
    ankle.z() = std::max(ankle.z(), p.foot_radius + 0.01);
    body.limb(hip, knee, p.thigh_radius, clothing.bottom);
    body.limb(knee, ankle, p.shank_radius, clothing.bottom);
    const Vector3 heel{ankle.x() - 0.03 * h, ankle.y(), std::max(p.foot_radius, ankle.z() - 0.02 * h)};
    const Vector3 toe{ankle.x() + 0.1 * h, ankle.y(), std::max(p.foot_radius, ankle.z() - 0.035 * h)};
    body.limb(heel, toe, p.foot_radius, clothing.shoes);

    double upper_arm = 0.0;
    double forearm = 0.0;
    if (pushing) {
      upper_arm = kPushUpperArm;
      forearm = kPushForearm;
    } else if (sitting) {
      upper_arm = 0.25;
      forearm = 1.35 + 0.08 * std::sin(2.0 * kPi * 0.3 * time + sway_phase + side);
    } else if (m > 0.0) {
      upper_arm = -0.35 * m * std::sin(leg_phase);
      forearm = upper_arm + 0.3;
    } else {
      upper_arm = 0.04 * std::sin(2.0 * kPi * 0.2 * time + sway_phase + side);
      forearm = upper_arm + 0.12;
    }
    // A raised hand: the elbow forward and the forearm up towards the face.
    const double raise = pose.arm_raise[side > 0.0 ? 0 : 1];
    upper_arm += raise * (0.5 - upper_arm);
    forearm += raise * (2.5 - forearm);
    const Vector3 shoulder = Vector3(0.0, side * p.shoulder_half_width, p.shoulder_z) + upper;
    const Vector3 elbow = shoulder + along(p.upper_arm_length, upper_arm, side * 0.03);
    const Vector3 hand = elbow + along(p.forearm_length, forearm, side * 0.01);
    body.limb(shoulder, elbow, p.upper_arm_radius, clothing.top);
    body.limb(elbow, hand, p.forearm_radius, clothing.top);
  }
}

Placement chair_under(const PersonSpec& person) {
  const Proportions p = proportions(person.height);
  // Far enough forward that the back rest touches, but does not cut into, the torso.
  const double forward = 0.18 - p.torso_depth;
  return {{person.at.x + forward * std::cos(person.heading),
           person.at.y + forward * std::sin(person.heading)},
          person.heading,
          0.0};
}

Placement trolley_ahead(const PersonSpec& person, const PersonPose& pose) {
  const double ahead = push_reach(proportions(person.height)) + kTrolleyHandleX;
  return {{pose.position.x + ahead * std::cos(pose.heading),
           pose.position.y + ahead * std::sin(pose.heading)},
          pose.heading,
          0.0};
}

}  // namespace pnlidar::sim::detail
