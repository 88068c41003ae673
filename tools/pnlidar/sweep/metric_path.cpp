#include "metric_path.h"

#include <vector>

#include <fmt/format.h>

namespace pnlidar::sweep {

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

struct Walk {
  const nlohmann::json* node = nullptr;  // where it ended
  std::size_t depth = 0;                 // parts matched
};

// A list is indexed by number: rounds.3.ap.
Walk walk(const nlohmann::json& root, const std::vector<std::string>& parts) {
  Walk w{&root, 0};
  for (const std::string& p : parts) {
    const nlohmann::json& n = *w.node;
    if (n.is_object() && n.contains(p)) {
      w.node = &n[p];
    } else if (n.is_array() && !p.empty() && p.find_first_not_of("0123456789") == std::string::npos &&
               std::stoull(p) < n.size()) {
      w.node = &n[std::stoull(p)];
    } else {
      return w;
    }
    ++w.depth;
  }
  return w;
}

std::string keys_of(const nlohmann::json& n) {
  if (n.is_array()) return fmt::format("a list of {} (index it by number)", n.size());
  if (!n.is_object()) return "a value, not a map";
  std::vector<std::string> keys;
  for (auto it = n.begin(); it != n.end(); ++it) keys.push_back(it.key());
  return keys.empty() ? "no keys" : fmt::format("{}", fmt::join(keys, ", "));
}

}  // namespace

MetricLookup lookup_metric(const nlohmann::json& metrics, const nlohmann::json& timings, const std::string& path) {
  const auto parts = split(path);
  MetricLookup out;
  const Walk in_metrics = walk(metrics, parts), in_timings = walk(timings, parts);
  for (const Walk* w : {&in_metrics, &in_timings}) {
    if (w->depth != parts.size()) continue;
    out.found = true;
    const nlohmann::json& v = *w->node;
    if (v.is_number()) out.value = v.get<double>();
    else if (v.is_boolean()) out.value = v.get<bool>() ? 1.0 : 0.0;
    return out;
  }
  const bool timings_deeper = in_timings.depth > in_metrics.depth;
  const Walk& best = timings_deeper ? in_timings : in_metrics;
  const char* file = timings_deeper ? "timings.json" : "metrics.json";
  std::string matched;
  for (std::size_t i = 0; i < best.depth; ++i) matched += (i ? "." : "") + parts[i];
  out.problem = best.depth == 0
                    ? fmt::format("'{}' is in neither metrics.json nor timings.json; metrics.json has: {}; timings.json "
                                  "has: {}",
                                  parts[0], keys_of(metrics), keys_of(timings))
                    : fmt::format("{} has '{}' but no '{}' under it; there: {}", file, matched, parts[best.depth],
                                  keys_of(*best.node));
  return out;
}

}  // namespace pnlidar::sweep
