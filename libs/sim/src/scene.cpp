#include "scene.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "body.hpp"
#include "furniture.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr double kRoomWallThickness = 0.3;

struct TypeDefaults {
  const char* name;
  const char* material;
  PointClass point_class;
};

TypeDefaults defaults_for(ObjectType type) {
  switch (type) {
    case ObjectType::box: return {"box", "wood", PointClass::furniture};
    case ObjectType::cylinder: return {"cylinder", "metal", PointClass::furniture};
    case ObjectType::wall: return {"wall", "painted", PointClass::wall};
    case ObjectType::glass: return {"glass", "glass", PointClass::glass};
    case ObjectType::pillar: return {"pillar", "concrete", PointClass::pillar};
    case ObjectType::table: return {"table", "wood", PointClass::furniture};
    case ObjectType::chair: return {"chair", "plastic", PointClass::furniture};
    case ObjectType::bench: return {"bench", "wood", PointClass::furniture};
    case ObjectType::plant: return {"plant", "foliage", PointClass::plant};
    case ObjectType::bin: return {"bin", "metal", PointClass::furniture};
    case ObjectType::trolley: return {"trolley", "wire_mesh", PointClass::trolley};
  }
  return {"object", "painted", PointClass::background};
}

double or_default(double value, double fallback) { return value > 0.0 ? value : fallback; }

class SceneBuilder {
 public:
  SceneBuilder(const Scenario& scenario, const MaterialTable& materials)
      : scenario_(scenario), materials_(materials) {}

  StaticScene build(const std::vector<PersonSpec>& people) {
    const RoomSpec& room = scenario_.room;
    scene_.floor = materials_.surface(room.floor_material, PointClass::floor, add_object("floor", PointClass::floor));
    if (room.ceiling_height > 0.0) {
      scene_.has_ceiling = true;
      scene_.ceiling_z = room.ceiling_height;
      scene_.ceiling = materials_.surface(room.ceiling_material, PointClass::ceiling,
                                          add_object("ceiling", PointClass::ceiling));
    }
    if (room.walls) add_room_walls();
    for (std::size_t i = 0; i < scenario_.objects.size(); ++i) add(scenario_.objects[i], i);
    for (std::size_t i = 0; i < people.size(); ++i) {
      const PersonSpec& person = people[i];
      if (person.kind != PersonKind::sitting || !person.chair) continue;
      const std::uint16_t id =
          add_object("chair of person " + std::to_string(i + 1), PointClass::furniture);
      append_chair(chair_under(person), person.seat_height,
                   materials_.surface("plastic", PointClass::furniture, id), scene_.primitives);
    }
    return std::move(scene_);
  }

 private:
  std::uint16_t add_object(std::string name, PointClass point_class) {
    if (scene_.objects.size() >= 65535) throw std::invalid_argument("more than 65535 static objects");
    scene_.objects.push_back({std::move(name), point_class});
    return static_cast<std::uint16_t>(scene_.objects.size());
  }

  double wall_height() const { return scenario_.room.walls ? scenario_.room.wall_height : 3.0; }

  double ceiling_or_wall_height() const {
    if (scenario_.room.ceiling_height > 0.0) return scenario_.room.ceiling_height;
    return scenario_.room.walls ? scenario_.room.wall_height : 4.0;
  }

  void add_room_walls() {
    const RoomSpec& room = scenario_.room;
    const auto [x0, y0, x1, y1] = room.bounds;
    const double half = 0.5 * kRoomWallThickness;
    const double h = room.wall_height;
    const double cx = 0.5 * (x0 + x1);
    const double cy = 0.5 * (y0 + y1);
    const double half_x = 0.5 * (x1 - x0) + kRoomWallThickness;
    const double half_y = 0.5 * (y1 - y0) + kRoomWallThickness;
    struct Side {
      const char* name;
      Vector3 centre;
      Vector3 half_size;
    };
    const Side sides[] = {
        {"room wall west", {x0 - half, cy, 0.5 * h}, {half, half_y, 0.5 * h}},
        {"room wall east", {x1 + half, cy, 0.5 * h}, {half, half_y, 0.5 * h}},
        {"room wall south", {cx, y0 - half, 0.5 * h}, {half_x, half, 0.5 * h}},
        {"room wall north", {cx, y1 + half, 0.5 * h}, {half_x, half, 0.5 * h}},
    };
    for (const Side& side : sides) {
      const std::uint16_t id = add_object(side.name, PointClass::wall);
      scene_.primitives.push_back(make_box(side.centre, side.half_size, 0.0,
                                           materials_.surface(room.wall_material, PointClass::wall, id)));
    }
  }

  void add(const ObjectSpec& object, std::size_t index) {
    const TypeDefaults defaults = defaults_for(object.type);
    const PointClass point_class = object.point_class.value_or(defaults.point_class);
    const std::uint16_t id = add_object(
        object.name.empty() ? std::string(defaults.name) + " " + std::to_string(index) : object.name,
        point_class);
    const std::string& material = object.material.empty() ? defaults.material : object.material;
    const Surface surface = materials_.surface(material, point_class, id);
    const Placement place{object.at, object.yaw, object.base_z};
    std::vector<Primitive>& out = scene_.primitives;
    switch (object.type) {
      case ObjectType::box: {
        out.push_back(make_box(place.world(0.0, 0.0, 0.5 * object.height),
                               {0.5 * object.size.x, 0.5 * object.size.y, 0.5 * object.height},
                               object.yaw, surface));
        break;
      }
      case ObjectType::cylinder:
        out.push_back(make_cylinder(object.at.x, object.at.y, object.base_z, object.height,
                                    object.radius, surface));
        break;
      case ObjectType::wall:
      case ObjectType::glass: add_panel(object, surface); break;
      case ObjectType::pillar: {
        const double height = or_default(object.height, ceiling_or_wall_height());
        if (object.size.x > 0.0) {
          out.push_back(make_box(place.world(0.0, 0.0, 0.5 * height),
                                 {0.5 * object.size.x, 0.5 * object.size.y, 0.5 * height},
                                 object.yaw, surface));
        } else {
          out.push_back(make_cylinder(object.at.x, object.at.y, object.base_z, height,
                                      or_default(object.radius, 0.3), surface));
        }
        break;
      }
      case ObjectType::table: {
        const double height = or_default(object.height, 0.75);
        if (object.size.x > 0.0 || object.radius <= 0.0) {
          append_table(place, or_default(object.size.x, 1.2), or_default(object.size.y, 0.8),
                       height, surface, out);
        } else {
          append_round_table(place, object.radius, height, surface, out);
        }
        break;
      }
      case ObjectType::chair:
        append_chair(place, or_default(object.height, 0.45), surface, out);
        break;
      case ObjectType::bench:
        append_bench(place, or_default(object.size.x, 1.8), or_default(object.size.y, 0.45),
                     or_default(object.height, 0.45), surface, out);
        break;
      case ObjectType::plant:
        append_plant(place, or_default(object.radius, 0.35), or_default(object.height, 1.2),
                     materials_.surface("plastic", point_class, id), surface, out);
        break;
      case ObjectType::bin:
        out.push_back(make_cylinder(object.at.x, object.at.y, object.base_z,
                                    or_default(object.height, 0.8), or_default(object.radius, 0.2),
                                    surface));
        break;
      case ObjectType::trolley:
        append_trolley(place, surface, materials_.surface("metal", point_class, id), out);
        break;
    }
  }

  // A wall or glass pane between two points.
  void add_panel(const ObjectSpec& object, const Surface& surface) {
    const bool glass = object.type == ObjectType::glass;
    const double thickness = or_default(object.thickness, glass ? 0.02 : 0.2);
    const double height = or_default(object.height, glass ? 3.0 : wall_height());
    const double dx = object.to.x - object.from.x;
    const double dy = object.to.y - object.from.y;
    const Vector3 centre{0.5 * (object.from.x + object.to.x), 0.5 * (object.from.y + object.to.y),
                         object.base_z + 0.5 * height};
    scene_.primitives.push_back(make_box(centre, {0.5 * std::hypot(dx, dy), 0.5 * thickness, 0.5 * height},
                                         std::atan2(dy, dx), surface));
  }

  const Scenario& scenario_;
  const MaterialTable& materials_;
  StaticScene scene_;
};

}  // namespace

MaterialTable::MaterialTable(const std::vector<MaterialSpec>& scenario_materials)
    : materials_(scenario_materials) {
  // Scenario materials come first so that they override built-in ones of the same name.
  for (const MaterialSpec& builtin : builtin_materials()) materials_.push_back(builtin);
}

Surface MaterialTable::surface(const std::string& name, PointClass point_class,
                               std::uint16_t static_object) const {
  for (const MaterialSpec& material : materials_) {
    if (material.name != name) continue;
    Surface surface;
    surface.reflectivity = static_cast<float>(material.reflectivity);
    surface.transmission = static_cast<float>(material.transmission);
    surface.grazing_cos = material.grazing_dropout_deg >= 90.0
                              ? 0.0f
                              : static_cast<float>(std::cos(material.grazing_dropout_deg * std::numbers::pi / 180.0));
    surface.point_class = point_class;
    surface.static_object = static_object;
    return surface;
  }
  throw std::invalid_argument("unknown material '" + name + "'");
}

Surface MaterialTable::surface(double reflectivity, PointClass point_class) const {
  Surface surface;
  surface.reflectivity = static_cast<float>(reflectivity);
  surface.point_class = point_class;
  return surface;
}

StaticScene build_static_scene(const Scenario& scenario, const std::vector<PersonSpec>& people,
                               const MaterialTable& materials) {
  return SceneBuilder(scenario, materials).build(people);
}

}  // namespace pnlidar::sim::detail
