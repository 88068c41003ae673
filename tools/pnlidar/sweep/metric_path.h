#pragma once

// A sweep's metric, a dotted path such as seg_adaptive.precision or
// stages.cluster.median_ms, looked up in a finished cell's metrics.json and then its
// timings.json.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace pnlidar::sweep {

struct MetricLookup {
  std::optional<double> value;  // a number (true/false read as 1/0)
  bool found = false;           // the path exists (its value may be null or not a number)
  std::string problem;          // when not found: where the path stops, and the keys that exist there
};

MetricLookup lookup_metric(const nlohmann::json& metrics, const nlohmann::json& timings, const std::string& path);

}  // namespace pnlidar::sweep
