#pragma once

#include <cmath>
#include <string>

#include "pnlidar/sim/scenario.hpp"
#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::sim::testing {

std::string scenario_path(const std::string& file_name);
Scenario load_named(const std::string& file_name);

// A scenario from inline YAML; `body` is appended to a header giving a VLP-16 at the origin.
Scenario inline_scenario(const std::string& body, int frames = 1);

inline double horizontal_range(const SimPoint& p) { return std::hypot(p.x, p.y); }

const ObjectTruth* find_object(const Frame& frame, std::int32_t id);

}  // namespace pnlidar::sim::testing
