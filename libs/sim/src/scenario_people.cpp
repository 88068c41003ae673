// The dynamic parts of a scenario: people (alone or in groups) and generated crowds.
#include <array>
#include <cmath>

#include "scenario_sections.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr std::array<std::string_view, 6> kKindNames = {"walker",   "child",          "standing",
                                                        "sitting",  "trolley_pusher", "group"};
constexpr std::size_t kGroupKind = 5;

constexpr double kMinHeight = 0.8;
constexpr double kMaxHeight = 2.2;
constexpr double kMinSpeed = 0.3;
constexpr double kMaxSpeed = 2.5;

void read_common(MapReader& map, PersonSpec& person) {
  person.start_time = map.number("start_time", 0.0, 0.0, 1e7);
  person.end_time = map.number("end_time", person.end_time, 0.0, 1e9);
  if (map.has("end_time") && person.end_time <= person.start_time) {
    map.problem("end_time", ": must be after start_time");
  }
  person.top_reflectivity = map.number("top_reflectivity", -1.0, 0.0, 1.0);
  person.bottom_reflectivity = map.number("bottom_reflectivity", -1.0, 0.0, 1.0);
}

void read_walk(MapReader& map, PersonSpec& person, double default_speed) {
  map.require("path");
  person.path.waypoints = map.points("path", 2);
  person.path.speed = map.number("speed", default_speed, kMinSpeed, kMaxSpeed);
  person.path.start_offset = map.number("start_offset", 0.0, 0.0, 1e6);
  person.path.repeat = read_repeat(map, Repeat::loop).value_or(Repeat::loop);
}

void read_place(MapReader& map, PersonSpec& person) {
  map.require("at");
  if (auto at = map.point("at")) person.at = *at;
  person.heading = radians(map.number("heading", 0.0, -720.0, 720.0));
}

// A group walks one path side by side: members share the path and the walking phase and
// keep their lateral offsets, centred on the path.
void parse_group(MapReader& map, int group_number, std::vector<PersonSpec>& people) {
  map.require("heights");
  const YAML::Node heights = map.child("heights");
  std::vector<double> member_heights;
  if (heights.IsDefined()) {
    if (!heights.IsSequence() || heights.size() < 2) {
      map.problem("heights", ": expected a list of at least 2 heights in metres");
    } else {
      for (std::size_t i = 0; i < heights.size(); ++i) {
        double height = 0.0;
        if (read_number(map.origin(), heights[i], map.path_of("heights") + "[" + std::to_string(i) + "]",
                        kMinHeight, kMaxHeight, height)) {
          member_heights.push_back(height);
        }
      }
    }
  }
  const double spacing = map.number("spacing", 0.7, 0.3, 5.0);
  PersonSpec member;
  read_walk(map, member, 1.1);
  read_common(map, member);
  member.group = group_number;
  map.report_unknown_keys("for kind 'group'");
  if (member_heights.empty()) return;
  const double centre = 0.5 * static_cast<double>(member_heights.size() - 1);
  for (std::size_t i = 0; i < member_heights.size(); ++i) {
    member.height = member_heights[i];
    member.kind = member.height < 1.45 ? PersonKind::child : PersonKind::walker;
    member.lateral_offset = (centre - static_cast<double>(i)) * spacing;
    people.push_back(member);
  }
}

void parse_person(MapReader& map, int& groups, std::vector<PersonSpec>& people) {
  map.require("kind");
  const std::optional<std::size_t> kind = map.choice("kind", kKindNames);
  if (!kind) return;
  if (*kind == kGroupKind) {
    parse_group(map, ++groups, people);
    return;
  }
  PersonSpec person;
  person.kind = static_cast<PersonKind>(*kind);
  const double default_height = person.kind == PersonKind::child ? 1.2 : 1.75;
  person.height = map.number("height", default_height, kMinHeight, kMaxHeight);
  switch (person.kind) {
    case PersonKind::walker:
    case PersonKind::trolley_pusher: read_walk(map, person, 1.2); break;
    case PersonKind::child: read_walk(map, person, 1.0); break;
    case PersonKind::standing: read_place(map, person); break;
    case PersonKind::sitting:
      read_place(map, person);
      person.seat_height = map.number("seat_height", 0.45, 0.2, 1.0);
      person.chair = map.boolean("chair", true);
      break;
  }
  read_common(map, person);
  map.report_unknown_keys("for kind '" + std::string(kKindNames[*kind]) + "'");
  people.push_back(person);
}

void parse_mix(MapReader& crowd, CrowdSpec& spec) {
  if (!crowd.has("mix")) return;
  MapReader mix(crowd.child("mix"), crowd.path_of("mix"), crowd.origin());
  spec.walker_weight = mix.number("walker", 0.0, 0.0, 1e6);
  spec.child_weight = mix.number("child", 0.0, 0.0, 1e6);
  spec.trolley_pusher_weight = mix.number("trolley_pusher", 0.0, 0.0, 1e6);
  spec.standing_weight = mix.number("standing", 0.0, 0.0, 1e6);
  mix.report_unknown_keys();
  if (mix.valid() && spec.walker_weight + spec.child_weight + spec.trolley_pusher_weight +
                             spec.standing_weight <= 0.0) {
    mix.problem_here("at least one weight must be positive");
  }
}

}  // namespace

void parse_people(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  scenario.people.clear();
  int groups = 0;
  for_each_item(node, origin, "people",
                [&](MapReader& map) { parse_person(map, groups, scenario.people); });
}

void parse_crowds(const YAML::Node& node, const Origin& origin, Scenario& scenario) {
  scenario.crowds.clear();
  for_each_item(node, origin, "crowds", [&](MapReader& map) {
    CrowdSpec crowd;
    map.require("count");
    map.require("area");
    crowd.count = static_cast<int>(map.number("count", 0, 1, 10000));
    const std::vector<double> area = map.numbers("area", 4, -1e4, 1e4);
    if (area.size() == 4) {
      if (area[2] - area[0] < 1.0 || area[3] - area[1] < 1.0) {
        map.problem("area", ": must be [xmin, ymin, xmax, ymax], at least 1 m each way");
      }
      crowd.area = {area[0], area[1], area[2], area[3]};
    }
    parse_mix(map, crowd);
    crowd.height_range = map.range("height", kMinHeight, kMaxHeight).value_or(crowd.height_range);
    crowd.speed_range = map.range("speed", kMinSpeed, kMaxSpeed).value_or(crowd.speed_range);
    crowd.waypoints = static_cast<int>(map.number("waypoints", crowd.waypoints, 2, 100));
    crowd.repeat = read_repeat(map, Repeat::loop).value_or(Repeat::loop);
    map.report_unknown_keys();
    scenario.crowds.push_back(crowd);
  });
}

}  // namespace pnlidar::sim::detail
