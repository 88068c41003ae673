#include "test_support.hpp"

namespace pnlidar::sim::testing {

std::string scenario_path(const std::string& file_name) {
  return std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/" + file_name;
}

Scenario load_named(const std::string& file_name) { return load_scenario(scenario_path(file_name)); }

Scenario inline_scenario(const std::string& body, int frames) {
  const std::string header = "frames: " + std::to_string(frames) +
                             "\nsensor: {model: vlp16, mount_height: 0.8}\nrobot: {pose: [0, 0, 0]}\n";
  return parse_scenario(header + body, "inline.yaml");
}

const ObjectTruth* find_object(const Frame& frame, std::int32_t id) {
  for (const ObjectTruth& object : frame.objects) {
    if (object.id == id) return &object;
  }
  return nullptr;
}

}  // namespace pnlidar::sim::testing
