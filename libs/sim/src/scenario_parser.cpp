#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pnlidar/sim/scenario.hpp"
#include "scenario_sections.hpp"
#include "yaml_reader.hpp"

namespace pnlidar::sim {
namespace {

using detail::MapReader;
using detail::Origin;
using detail::Problems;

constexpr int kMaxExtendsDepth = 8;

// Frame count may be given as frames or as a duration; the latest file to say either wins.
struct Length {
  std::optional<double> frames;
  std::optional<double> duration;
};

bool is_directory(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

// A directory opens as an empty stream, which would read as an empty scenario of that name.
std::optional<std::string> read_text_file(const std::string& path) {
  if (is_directory(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<YAML::Node> parse_yaml(std::string_view text, const std::string& file,
                                     Problems& problems) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& error) {
    problems.add(file, error.mark, "YAML syntax error: " + error.msg);
  }
  return std::nullopt;
}

void parse_document(std::string_view text, const std::string& file, int depth, Scenario& scenario,
                    Length& length, Problems& problems);

void parse_extends(MapReader& top, const std::string& file, int depth, Scenario& scenario,
                   Length& length, Problems& problems) {
  const std::string base = top.text("extends", "");
  if (base.empty()) return;
  if (depth >= kMaxExtendsDepth) {
    top.problem("extends", ": more than " + std::to_string(kMaxExtendsDepth) +
                               " nested 'extends' (a cycle?)");
    return;
  }
  const std::string base_path =
      (std::filesystem::path(file).parent_path() / base).lexically_normal().string();
  const std::optional<std::string> base_text = read_text_file(base_path);
  if (!base_text) {
    top.problem("extends", " = " + base + "; cannot open '" + base_path + "'" +
                               (is_directory(base_path) ? ": it is a directory" : ""));
    return;
  }
  parse_document(*base_text, base_path, depth + 1, scenario, length, problems);
}

void parse_document(std::string_view text, const std::string& file, int depth, Scenario& scenario,
                    Length& length, Problems& problems) {
  const std::optional<YAML::Node> root = parse_yaml(text, file, problems);
  if (!root) return;
  const Origin origin{&file, &problems};
  MapReader top(*root, "", origin);
  if (!top.valid()) {
    problems.add(file, YAML::Mark::null_mark(), "a scenario must be a mapping of keys");
    return;
  }
  // The base comes first, so that every key written here replaces the base's.
  parse_extends(top, file, depth, scenario, length, problems);
  top.text("description", "");
  if (top.has("name")) {
    scenario.name = top.text("name", scenario.name);
  } else if (depth == 0) {
    scenario.name = std::filesystem::path(file).stem().string();
  }

  const std::optional<double> frames = top.optional_number("frames", 1, 1e8);
  const std::optional<double> duration = top.optional_number("duration", 0.01, 1e7);
  if (top.has("frames") && top.has("duration")) {
    top.problem("duration", ": give either 'frames' or 'duration', not both");
  }
  if (top.has("frames") || top.has("duration")) length = {frames, duration};
  if (frames && *frames != std::floor(*frames)) top.problem("frames", ": must be a whole number");
  if (top.has("layout_seed")) {
    scenario.layout_seed =
        static_cast<std::uint64_t>(top.number("layout_seed", 1, 0, 9007199254740992.0));
  }

  if (top.has("idle_motion")) {
    if (const auto motion = top.choice("idle_motion", kIdleMotionNames))
      scenario.idle_motion = static_cast<IdleMotion>(*motion);
  }

  // Materials first: the sections after them may name the new ones.
  if (top.has("materials")) detail::parse_materials(top.child("materials"), origin, scenario);
  if (top.has("sensor")) detail::parse_sensor(top.child("sensor"), origin, scenario);
  if (top.has("robot")) detail::parse_robot(top.child("robot"), origin, scenario);
  if (top.has("room")) detail::parse_room(top.child("room"), origin, scenario);
  if (top.has("objects")) detail::parse_objects(top.child("objects"), origin, scenario);
  if (top.has("people")) detail::parse_people(top.child("people"), origin, scenario);
  if (top.has("crowds")) detail::parse_crowds(top.child("crowds"), origin, scenario);
  top.report_unknown_keys();
}

Scenario parse_root(std::string_view text, const std::string& source_name) {
  Scenario scenario;
  scenario.source = source_name;
  scenario.sensor = sensor_by_name("vlp16");
  Length length;
  Problems problems;
  parse_document(text, source_name, 0, scenario, length, problems);
  if (length.frames) {
    scenario.frames = static_cast<std::size_t>(*length.frames);
  } else if (length.duration) {
    scenario.frames = static_cast<std::size_t>(std::llround(*length.duration * scenario.sensor.rate_hz));
    if (scenario.frames == 0) scenario.frames = 1;
  } else if (problems.empty()) {
    problems.add(source_name, YAML::Mark::null_mark(),
                 "missing required key 'frames' (or 'duration' in seconds)");
  }
  if (!problems.empty()) throw ScenarioError(std::move(problems.list()));
  return scenario;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error(join_lines(problems)), problems_(std::move(problems)) {}

Scenario load_scenario(const std::string& path) {
  const std::optional<std::string> text = read_text_file(path);
  if (!text) throw ScenarioError({path + ": cannot open scenario file" + (is_directory(path) ? ": it is a directory" : "")});
  return parse_root(*text, path);
}

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name) {
  return parse_root(yaml_text, source_name);
}

}  // namespace pnlidar::sim
