#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pnlidar/sim/sensor.hpp"
#include "pnlidar/sim/types.hpp"

// A scenario is a world (room, furniture, people, robot motion) plus a sensor, parsed from
// YAML. The README next to this library documents every key.
namespace pnlidar::sim {

enum class Repeat : std::uint8_t {
  none,      // stop at the last waypoint and stand there
  loop,      // closed polygon: the last waypoint joins back to the first
  pingpong,  // walk back and forth along the polyline
  restart,   // reappear at the first waypoint after reaching the last
};

struct PathSpec {
  std::vector<Vec2> waypoints;  // world metres; empty means the thing does not move
  double speed = 1.2;           // m/s
  Repeat repeat = Repeat::loop;
  double start_offset = 0.0;  // metres already travelled along the path at start_time
};

struct MaterialSpec {
  std::string name;
  double reflectivity = 0.5;           // 0..1, diffuse reflectance at 905 nm
  double transmission = 0.0;           // probability that a beam passes through
  double grazing_dropout_deg = 90.0;   // beams hitting at a larger incidence angle return nothing
};

// Materials every scenario can use by name; a scenario's `materials` may override them.
std::span<const MaterialSpec> builtin_materials();

enum class ObjectType : std::uint8_t {
  box, cylinder, wall, glass, pillar, table, chair, bench, plant, bin, trolley,
};

struct ObjectSpec {
  ObjectType type = ObjectType::box;
  std::string name;        // empty: "<type> <index>"
  Vec2 at;                 // centre of the footprint on the floor
  Vec2 from, to;           // wall and glass end points
  double base_z = 0.0;     // bottom above the floor
  Vec2 size;               // footprint length (along yaw) and width; 0 = type default
  double height = 0.0;     // 0 = type default
  double radius = 0.0;     // 0 = type default (or a rectangular footprint where allowed)
  double thickness = 0.0;  // walls and glass; 0 = type default
  double yaw = 0.0;        // radians
  std::string material;    // empty = type default
  std::optional<PointClass> point_class;  // empty = type default
};

enum class PersonKind : std::uint8_t { walker, child, standing, sitting, trolley_pusher };

// What standing and sitting people do while they wait. `sway`: a centimetre-scale sway, no
// more (the scenes' default, stiller than real people). `fidget`: they also shift their
// weight, step, turn, lean and raise a hand every few seconds.
enum class IdleMotion : std::uint8_t { sway, fidget };
inline constexpr std::string_view kIdleMotionNames[] = {"sway", "fidget"};

std::string_view to_string(PersonKind kind);

struct PersonSpec {
  PersonKind kind = PersonKind::walker;
  double height = 1.75;  // metres, top of the head above the floor
  PathSpec path;         // walker, child, trolley_pusher
  Vec2 at;               // standing, sitting
  double heading = 0.0;  // radians; standing and sitting
  double start_time = 0.0;                                   // seconds; absent before
  double end_time = std::numeric_limits<double>::infinity();  // seconds; absent from then on
  double lateral_offset = 0.0;  // metres to the left of the path (members of a group)
  int group = 0;                // 0 = alone; otherwise the 1-based group number
  double seat_height = 0.45;    // sitting
  bool chair = true;            // sitting: put a chair under the person
  double top_reflectivity = -1.0;     // clothing; negative = drawn from layout_seed
  double bottom_reflectivity = -1.0;
};

// People generated at random (from the scenario's layout_seed) inside an area, on paths
// that keep clear of the static objects.
struct CrowdSpec {
  int count = 0;
  std::array<double, 4> area{};  // xmin, ymin, xmax, ymax
  double walker_weight = 1.0;
  double child_weight = 0.0;
  double trolley_pusher_weight = 0.0;
  double standing_weight = 0.0;
  Vec2 height_range{1.55, 1.95};  // adults; children get 1.0..1.4
  Vec2 speed_range{0.8, 1.5};
  int waypoints = 5;
  Repeat repeat = Repeat::loop;
};

struct RoomSpec {
  bool walls = false;              // four walls around `bounds`
  std::array<double, 4> bounds{};  // xmin, ymin, xmax, ymax (inner faces of the walls)
  double wall_height = 4.0;
  double ceiling_height = 0.0;  // 0 = no ceiling
  std::string floor_material = "floor_tiles";
  std::string wall_material = "painted";
  std::string ceiling_material = "painted";
};

struct OdometryNoise {
  double translation_per_m = 0.02;  // sigma of the distance error per metre driven
  double rotation_per_rad = 0.02;   // sigma of the heading error per radian turned
  double rotation_per_m = 0.005;    // sigma of the heading drift per metre driven (rad/m)
};

struct RobotSpec {
  Vec2 position;         // stationary robot
  double yaw = 0.0;      // radians, stationary robot
  PathSpec path;         // non-empty waypoints: the robot drives (and `position` is unused)
  OdometryNoise odometry;
};

struct Scenario {
  std::string name;
  std::string source;  // file it was read from
  std::size_t frames = 0;
  std::uint64_t layout_seed = 1;
  SensorModel sensor;
  double mount_height = 0.8;  // sensor above the floor, metres
  RobotSpec robot;
  RoomSpec room;
  std::vector<MaterialSpec> materials;
  std::vector<ObjectSpec> objects;
  std::vector<PersonSpec> people;
  std::vector<CrowdSpec> crowds;
  IdleMotion idle_motion = IdleMotion::sway;

  double duration() const { return static_cast<double>(frames) / sensor.rate_hz; }
};

// Every problem found in a scenario, each as "file:line:col: path: message".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

Scenario load_scenario(const std::string& path);

// `source_name` is used in messages and to resolve `extends:` relative paths.
Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name);

}  // namespace pnlidar::sim
