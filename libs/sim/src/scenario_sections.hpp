#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string_view>

#include "pnlidar/sim/scenario.hpp"
#include "yaml_reader.hpp"

// One parser per top-level scenario section. Each replaces its part of the scenario, so
// that a file which `extends` another overrides whole sections.
namespace pnlidar::sim::detail {

void parse_materials(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_sensor(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_robot(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_room(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_objects(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_people(const YAML::Node& node, const Origin& origin, Scenario& scenario);
void parse_crowds(const YAML::Node& node, const Origin& origin, Scenario& scenario);

// Shared by the sections.
double radians(double degrees);
std::optional<Repeat> read_repeat(MapReader& map, Repeat fallback);
// A material name that the scenario knows (built in, or defined in `materials`).
std::string read_material(MapReader& map, std::string_view key, const Scenario& scenario);
// Reads a list section, calling `item(reader)` for each mapping in it.
template <typename Item>
void for_each_item(const YAML::Node& node, const Origin& origin, const std::string& path,
                   Item&& item) {
  if (!node.IsSequence()) {
    origin.problem(node, path, ": expected a list");
    return;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    MapReader reader(node[i], path + "[" + std::to_string(i) + "]", origin);
    if (!reader.valid()) {
      if (node[i].IsNull()) origin.problem(node[i], reader.path(), ": empty list item");
      continue;
    }
    item(reader);
  }
}

}  // namespace pnlidar::sim::detail
