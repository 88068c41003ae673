#include "pnlidar/sim/simulator.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "body.hpp"
#include "crowd.hpp"
#include "pnlidar/sim/rng.hpp"
#include "raycaster.hpp"
#include "robot.hpp"
#include "scene.hpp"

namespace pnlidar::sim {
namespace {

using detail::Primitive;
using detail::Surface;

// Independent random streams derived from the seeds.
constexpr std::uint64_t kClothingStream = 0xc107e5ULL;
constexpr std::uint64_t kCrowdStream = 0xc20dULL;
constexpr std::uint64_t kIdleStream = 0x1d1e0000ULL;
constexpr std::uint64_t kFrameStream = 0xf2a3eULL;

constexpr double kKeepOutRadius = 0.4;  // around people who stay put and the robot's start

Box3f to_box3f(const detail::Aabb& box) {
  Box3f out;
  for (int i = 0; i < 3; ++i) {
    out.min[i] = static_cast<float>(box.min[i]);
    out.max[i] = static_cast<float>(box.max[i]);
  }
  return out;
}

}  // namespace

struct Simulator::Impl {
  struct DynamicObject {
    ObjectClass object_class;
    std::size_t person;  // the person it is, or the person pushing it
  };

  Impl(Scenario scenario_in, std::uint64_t seed_in)
      : scenario(std::move(scenario_in)),
        seed(seed_in),
        materials(scenario.materials),
        people(scenario.people),
        scene(detail::build_static_scene(scenario, people, materials)),
        trajectory(scenario),
        odometry(trajectory, scenario.frames, scenario.robot.odometry, seed),
        caster(scenario.sensor) {
    add_crowds();
    dress_people();
  }

  void add_crowds() {
    detail::Obstacles obstacles;
    obstacles.disc_radius = kKeepOutRadius;
    for (const Primitive& primitive : scene.primitives) obstacles.primitives.push_back(&primitive);
    for (const PersonSpec& person : people) {
      if (!detail::walks(person.kind)) obstacles.discs.push_back(person.at);
    }
    // Around where the robot starts, driving or not, so that a scenario which only makes the
    // robot drive keeps the same crowd.
    const Pose start = trajectory.at_frame(0);
    obstacles.discs.push_back({start.x, start.y});
    for (std::size_t i = 0; i < scenario.crowds.size(); ++i) {
      const std::vector<PersonSpec> crowd = detail::generate_crowd(
          scenario.crowds[i], i, derive_seed(scenario.layout_seed, kCrowdStream + i), obstacles);
      people.insert(people.end(), crowd.begin(), crowd.end());
    }
  }

  void dress_people() {
    for (std::size_t i = 0; i < people.size(); ++i) {
      const PersonSpec& person = people[i];
      paths.emplace_back(person.path.waypoints, person.path.repeat);
      SplitMix64 rng(derive_seed(scenario.layout_seed, kClothingStream + i));
      const double top = rng.uniform(0.08, 0.65);
      const double bottom = rng.uniform(0.05, 0.45);
      sway_phase.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
      detail::Clothing look;
      look.top = materials.surface(person.top_reflectivity >= 0.0 ? person.top_reflectivity : top,
                                   PointClass::pedestrian);
      look.bottom = materials.surface(
          person.bottom_reflectivity >= 0.0 ? person.bottom_reflectivity : bottom, PointClass::pedestrian);
      look.head = materials.surface("hair", PointClass::pedestrian, 0);
      look.shoes = materials.surface("shoes", PointClass::pedestrian, 0);
      for (Surface* surface : {&look.top, &look.bottom, &look.head, &look.shoes}) {
        surface->owner = static_cast<std::int32_t>(i);
      }
      clothing.push_back(look);
      objects.push_back({ObjectClass::pedestrian, i});
    }
    for (std::size_t i = 0; i < people.size(); ++i) {
      if (people[i].kind != PersonKind::trolley_pusher) {
        trolley_of.push_back(-1);
        continue;
      }
      trolley_of.push_back(static_cast<int>(objects.size()));
      objects.push_back({ObjectClass::trolley, i});
    }
    trolley_basket = materials.surface("wire_mesh", PointClass::trolley, 0);
    trolley_frame = materials.surface("metal", PointClass::trolley, 0);
    poses.resize(people.size());
    owner_ranges.resize(objects.size());
    dynamics.reserve(people.size() * detail::kBodyPrimitives +
                     (objects.size() - people.size()) * detail::kTrolleyPrimitives);
  }

  void pose_dynamic_objects(double time) {
    dynamics.clear();
    for (std::size_t i = 0; i < people.size(); ++i) {
      poses[i] = detail::pose_person(people[i], paths[i], time);
      if (!poses[i].present) continue;
      if (scenario.idle_motion == IdleMotion::fidget)
        detail::fidget(people[i], derive_seed(scenario.layout_seed, kIdleStream + i), time, poses[i]);
      const std::size_t begin = dynamics.size();
      detail::append_body(people[i], poses[i], time, sway_phase[i], clothing[i], dynamics);
      owner_ranges[i] = {begin, dynamics.size()};
      if (trolley_of[i] >= 0) {
        const std::size_t trolley = static_cast<std::size_t>(trolley_of[i]);
        Surface basket = trolley_basket;
        Surface frame = trolley_frame;
        basket.owner = frame.owner = trolley_of[i];
        const std::size_t trolley_begin = dynamics.size();
        detail::append_trolley(detail::trolley_ahead(people[i], poses[i]), basket, frame, dynamics);
        owner_ranges[trolley] = {trolley_begin, dynamics.size()};
      }
    }
  }

  void describe_objects(const Pose& sensor, Frame& out) const {
    out.objects.clear();
    out.objects.reserve(objects.size());
    const detail::Vector3 origin{sensor.x, sensor.y, sensor.z};
    const double c = std::cos(sensor.yaw);
    const double s = std::sin(sensor.yaw);
    for (std::size_t index = 0; index < objects.size(); ++index) {
      const DynamicObject& object = objects[index];
      const detail::PersonPose& pose = poses[object.person];
      if (!pose.present) continue;
      ObjectTruth truth;
      truth.id = static_cast<std::int32_t>(index + 1);
      truth.object_class = object.object_class;
      truth.group = people[object.person].group;
      const detail::OwnerStats& seen = stats[index];
      truth.num_points = seen.points;
      truth.unoccluded_rays = seen.unoccluded_rays;
      if (seen.points > 0) {
        truth.hit_box = seen.hit_box;
        for (int i = 0; i < 3; ++i) truth.centroid[i] = static_cast<float>(seen.point_sum[i] / seen.points);
      }
      // Partially visible: fewer than half of the beams that would reach it unoccluded.
      truth.visibility = seen.points == 0                            ? Visibility::hidden
                         : 2 * seen.points >= seen.unoccluded_rays ? Visibility::visible
                                                                     : Visibility::partial;
      const auto [begin, end] = owner_ranges[index];
      detail::Aabb body = detail::bounding_box(dynamics[begin], origin, c, s);
      for (std::size_t p = begin + 1; p < end; ++p) {
        const detail::Aabb part = detail::bounding_box(dynamics[p], origin, c, s);
        body.min = body.min.cwiseMin(part.min);
        body.max = body.max.cwiseMax(part.max);
      }
      truth.body_box = to_box3f(body);
      truth.velocity = pose.velocity;
      truth.heading = pose.heading;
      if (object.object_class == ObjectClass::trolley) {
        truth.position = detail::trolley_ahead(people[object.person], pose).at;
        truth.height = body.max.z() - body.min.z();
      } else {
        truth.position = pose.position;
        truth.height = people[object.person].height;
      }
      out.objects.push_back(truth);
    }
  }

  void render(std::size_t frame_index, Frame& out) {
    if (frame_index >= scenario.frames) {
      throw std::out_of_range("frame " + std::to_string(frame_index) + " is past the last frame (" +
                              std::to_string(scenario.frames) + " frames)");
    }
    const double time = static_cast<double>(frame_index) / scenario.sensor.rate_hz;
    const Pose sensor = trajectory.at_frame(frame_index);
    pose_dynamic_objects(time);
    detail::SceneView view;
    view.statics = scene.primitives;
    view.dynamics = dynamics;
    view.dynamic_objects = objects.size();
    view.floor = scene.floor;
    view.has_ceiling = scene.has_ceiling;
    view.ceiling_z = scene.ceiling_z;
    view.ceiling = scene.ceiling;
    caster.cast(view, sensor, derive_seed(derive_seed(seed, kFrameStream), frame_index), out, stats);
    out.sequence = frame_index;
    out.stamp = time;
    out.true_pose = sensor;
    out.odom_pose = odometry.at_frame(frame_index);
    describe_objects(sensor, out);
  }

  Scenario scenario;
  std::uint64_t seed;
  detail::MaterialTable materials;
  std::vector<PersonSpec> people;  // explicit ones first; crowds are appended
  detail::StaticScene scene;
  detail::RobotTrajectory trajectory;
  detail::Odometry odometry;
  detail::RayCaster caster;

  std::vector<detail::PathFollower> paths;
  std::vector<detail::Clothing> clothing;
  std::vector<double> sway_phase;
  std::vector<int> trolley_of;  // per person: dynamic object index of the trolley, or -1
  std::vector<DynamicObject> objects;
  Surface trolley_basket;
  Surface trolley_frame;

  // Per-frame scratch, kept to avoid reallocating.
  std::vector<Primitive> dynamics;
  std::vector<std::pair<std::size_t, std::size_t>> owner_ranges;
  std::vector<detail::PersonPose> poses;
  std::vector<detail::OwnerStats> stats;
};

Simulator::Simulator(Scenario scenario, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(scenario), seed)) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

std::size_t Simulator::frame_count() const { return impl_->scenario.frames; }
double Simulator::rate_hz() const { return impl_->scenario.sensor.rate_hz; }
const Scenario& Simulator::scenario() const { return impl_->scenario; }
const SensorModel& Simulator::sensor() const { return impl_->scenario.sensor; }
const std::vector<StaticObjectInfo>& Simulator::static_objects() const {
  return impl_->scene.objects;
}
const std::vector<PersonSpec>& Simulator::people() const { return impl_->people; }
Pose Simulator::true_pose(std::size_t frame_index) const {
  return impl_->trajectory.at_frame(frame_index);
}
Pose Simulator::odom_pose(std::size_t frame_index) const {
  return impl_->odometry.at_frame(frame_index);
}
void Simulator::render(std::size_t frame_index, Frame& out) { impl_->render(frame_index, out); }

}  // namespace pnlidar::sim
