// The static parts of a scenario: materials, sensor, robot, room and objects.
#include <array>
#include <numbers>

#include "scenario_sections.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr double kWorldLimit = 10000.0;

constexpr std::array<std::string_view, 11> kObjectTypeNames = {
    "box", "cylinder", "wall", "glass", "pillar", "table", "chair", "bench", "plant", "bin", "trolley"};

constexpr std::array<std::string_view, 9> kStaticClassNames = {
    "background", "floor", "ceiling", "wall", "pillar", "glass", "furniture", "plant", "trolley"};
constexpr std::array<PointClass, 9> kStaticClasses = {
    PointClass::background, PointClass::floor,     PointClass::ceiling,
    PointClass::wall,       PointClass::pillar,    PointClass::glass,
    PointClass::furniture,  PointClass::plant,     PointClass::trolley};

constexpr std::array<std::string_view, 4> kRepeatNames = {"none", "loop", "pingpong", "restart"};

void read_at(MapReader& map, ObjectSpec& object) {
  map.require("at");
  if (auto at = map.point("at")) object.at = *at;
}

void read_size(MapReader& map, ObjectSpec& object, bool required) {
  if (required) map.require("size");
  const std::vector<double> size = map.numbers("size", 2, 0.01, 1000.0);
  if (size.size() == 2) object.size = {size[0], size[1]};
}

void read_round_or_square(MapReader& map, ObjectSpec& object) {
  if (map.has("radius") && map.has("size")) {
    map.problem("size", ": give either 'radius' (round) or 'size' (rectangular), not both");
  }
  object.radius = map.number("radius", 0.0, 0.01, 100.0);
  read_size(map, object, false);
}

void read_yaw(MapReader& map, ObjectSpec& object) {
  object.yaw = radians(map.number("yaw", 0.0, -720.0, 720.0));
}

void read_height(MapReader& map, ObjectSpec& object, bool required) {
  if (required) map.require("height");
  object.height = map.number("height", 0.0, 0.01, 200.0);
}

void parse_object(MapReader& map, const Scenario& scenario, ObjectSpec& object) {
  map.require("type");
  const std::optional<std::size_t> type = map.choice("type", kObjectTypeNames);
  if (!type) return;
  object.type = static_cast<ObjectType>(*type);
  object.name = map.text("name", "");
  object.material = read_material(map, "material", scenario);
  if (auto point_class = map.choice("class", kStaticClassNames)) {
    object.point_class = kStaticClasses[*point_class];
  }
  object.base_z = map.number("base_z", 0.0, 0.0, 200.0);
  switch (object.type) {
    case ObjectType::box:
      read_at(map, object);
      read_size(map, object, true);
      read_height(map, object, true);
      read_yaw(map, object);
      break;
    case ObjectType::cylinder:
      read_at(map, object);
      map.require("radius");
      object.radius = map.number("radius", 0.0, 0.005, 100.0);
      read_height(map, object, true);
      break;
    case ObjectType::wall:
    case ObjectType::glass: {
      map.require("from");
      map.require("to");
      if (auto from = map.point("from")) object.from = *from;
      if (auto to = map.point("to")) object.to = *to;
      if (std::hypot(object.to.x - object.from.x, object.to.y - object.from.y) < 0.01 &&
          map.has("from") && map.has("to")) {
        map.problem("to", ": must be at least 1 cm away from 'from'");
      }
      object.thickness = map.number("thickness", 0.0, 0.001, 10.0);
      read_height(map, object, false);
      break;
    }
    case ObjectType::pillar:
    case ObjectType::table:
      read_at(map, object);
      read_round_or_square(map, object);
      read_height(map, object, false);
      read_yaw(map, object);
      break;
    case ObjectType::chair:
    case ObjectType::trolley:
      read_at(map, object);
      read_yaw(map, object);
      if (object.type == ObjectType::chair) read_height(map, object, false);
      break;
    case ObjectType::bench:
      read_at(map, object);
      read_size(map, object, false);
      read_height(map, object, false);
      read_yaw(map, object);
      break;
    case ObjectType::plant:
    case ObjectType::bin:
      read_at(map, object);
      object.radius = map.number("radius", 0.0, 0.01, 10.0);
      read_height(map, object, false);
      break;
  }
  map.report_unknown_keys("for type '" + std::string(kObjectTypeNames[*type]) + "'");
}

}  // namespace

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::optional<Repeat> read_repeat(MapReader& map, Repeat fallback) {
  if (!map.has("repeat")) return fallback;
  if (auto index = map.choice("repeat", kRepeatNames)) return static_cast<Repeat>(*index);
  return std::nullopt;
}

std::string read_material(MapReader& map, std::string_view key, const Scenario& scenario) {
  if (!map.has(key)) return {};
  const std::string name = map.text(key, "");
  std::vector<std::string> known;
  for (const MaterialSpec& material : scenario.materials) known.push_back(material.name);
  for (const MaterialSpec& material : builtin_materials()) known.push_back(material.name);
  for (const std::string& candidate : known) {
    if (candidate == name) return name;
  }
  map.problem(key, " = " + name + "; unknown material" + did_you_mean(name, known) +
                       " (define it under 'materials')");
  return {};
}

void parse_materials(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  scenario.materials.clear();
  MapReader materials(node, "materials", origin);
  if (!materials.valid()) return;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = it->first.Scalar();
    MapReader map(it->second, materials.path_of(name), origin);
    materials.child(name);
    if (!map.valid()) continue;
    MaterialSpec material;
    material.name = name;
    map.require("reflectivity");
    material.reflectivity = map.number("reflectivity", 0.5, 0.0, 1.0);
    material.transmission = map.number("transmission", 0.0, 0.0, 1.0);
    material.grazing_dropout_deg = map.number("grazing_dropout_deg", 90.0, 0.0, 90.0);
    map.report_unknown_keys();
    scenario.materials.push_back(material);
  }
}

void parse_sensor(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  MapReader map(node, "sensor", origin);
  if (!map.valid()) return;
  scenario.sensor = sensor_by_name("vlp16");
  scenario.mount_height = 0.8;
  if (map.has("model")) {
    const std::string model = map.text("model", "vlp16");
    try {
      scenario.sensor = sensor_by_name(model);
    } catch (const std::invalid_argument&) {
      std::vector<std::string> known;
      std::string listed;
      for (std::string_view name : known_sensor_names()) {
        known.emplace_back(name);
        listed += (listed.empty() ? "" : ", ") + std::string(name);
      }
      map.problem("model", " = " + model + "; unknown sensor, known: " + listed +
                               did_you_mean(model, known));
    }
  }
  SensorModel& sensor = scenario.sensor;
  scenario.mount_height = map.number("mount_height", 0.8, 0.05, 10.0);
  sensor.rate_hz = map.number("rate_hz", sensor.rate_hz, 1.0, 50.0);
  sensor.columns = static_cast<int>(map.number("columns", sensor.columns, 16, 20000));
  sensor.min_range = map.number("min_range", sensor.min_range, 0.0, 10.0);
  sensor.max_range = map.number("max_range", sensor.max_range, 1.0, 1000.0);
  sensor.range_noise_sigma = map.number("range_noise_sigma", sensor.range_noise_sigma, 0.0, 1.0);
  sensor.dropout_prob = map.number("dropout_prob", sensor.dropout_prob, 0.0, 1.0);
  if (sensor.min_range >= sensor.max_range) {
    map.problem("min_range", ": must be below max_range");
  }
  map.report_unknown_keys();
}

void parse_robot(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  MapReader map(node, "robot", origin);
  if (!map.valid()) return;
  RobotSpec robot;
  if (map.has("pose") && map.has("path")) {
    map.problem("path", ": give either 'pose' (stationary) or 'path' (driving), not both");
  }
  const std::vector<double> pose = map.numbers("pose", 3, -kWorldLimit, kWorldLimit);
  if (pose.size() == 3) {
    robot.position = {pose[0], pose[1]};
    robot.yaw = radians(pose[2]);
  }
  robot.path.waypoints = map.points("path", 2);
  robot.path.speed = map.number("speed", 0.6, 0.05, 3.0);
  robot.path.start_offset = map.number("start_offset", 0.0, 0.0, 1e6);
  robot.path.repeat = read_repeat(map, Repeat::loop).value_or(Repeat::loop);
  if (map.has("odometry_noise")) {
    MapReader noise(map.child("odometry_noise"), map.path_of("odometry_noise"), origin);
    OdometryNoise& odometry = robot.odometry;
    odometry.translation_per_m = noise.number("translation_per_m", odometry.translation_per_m, 0, 1);
    odometry.rotation_per_rad = noise.number("rotation_per_rad", odometry.rotation_per_rad, 0, 1);
    odometry.rotation_per_m = noise.number("rotation_per_m", odometry.rotation_per_m, 0, 1);
    noise.report_unknown_keys();
  }
  map.report_unknown_keys();
  scenario.robot = robot;
}

void parse_room(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  MapReader map(node, "room", origin);
  if (!map.valid()) return;
  RoomSpec room;
  const std::vector<double> bounds = map.numbers("bounds", 4, -kWorldLimit, kWorldLimit);
  if (bounds.size() == 4) {
    if (bounds[0] >= bounds[2] || bounds[1] >= bounds[3]) {
      map.problem("bounds", ": must be [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax");
    } else {
      room.walls = true;
      room.bounds = {bounds[0], bounds[1], bounds[2], bounds[3]};
    }
  }
  room.wall_height = map.number("wall_height", room.wall_height, 0.1, 200.0);
  room.ceiling_height = map.number("ceiling_height", 0.0, 0.0, 200.0);
  if (room.ceiling_height > 0.0 && room.ceiling_height <= scenario.mount_height) {
    map.problem("ceiling_height", ": must be above the sensor (or 0 for no ceiling)");
  }
  for (auto [key, field] : {std::pair{"floor_material", &room.floor_material},
                            std::pair{"wall_material", &room.wall_material},
                            std::pair{"ceiling_material", &room.ceiling_material}}) {
    const std::string material = read_material(map, key, scenario);
    if (!material.empty()) *field = material;
  }
  map.report_unknown_keys();
  scenario.room = room;
}

void parse_objects(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  scenario.objects.clear();
  for_each_item(node, origin, "objects", [&](MapReader& map) {
    ObjectSpec object;
    parse_object(map, scenario, object);
    scenario.objects.push_back(object);
  });
}

}  // namespace pnlidar::sim::detail
