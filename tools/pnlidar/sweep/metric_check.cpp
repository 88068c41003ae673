#include "metric_check.h"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "metric_path.h"

namespace pnlidar::sweep {

namespace {
nlohmann::json read_json(const std::filesystem::path& f) {
  std::ifstream in(f);
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}
}  // namespace

MetricCheck::MetricCheck(const std::vector<Metric>& metrics, const std::vector<Cell>& cells)
    : metrics_(metrics), found_(metrics.size(), false), problem_(metrics.size()) {
  for (const Cell& c : cells) waiting_.insert(c.pipeline);
}

bool MetricCheck::add(std::size_t pipeline, const std::filesystem::path& dir, const std::string& cell) {
  if (!waiting_.erase(pipeline)) return ok_;
  const nlohmann::json m = read_json(dir / "metrics.json"), t = read_json(dir / "timings.json");
  for (std::size_t i = 0; i < found_.size(); ++i) {
    const MetricLookup l = lookup_metric(m, t, metrics_[i].path);
    if (l.found) found_[i] = true;
    else if (problem_[i].empty()) problem_[i] = fmt::format("not in cell {}: {}", cell, l.problem);
  }
  if (!waiting_.empty()) return ok_;
  for (std::size_t i = 0; i < found_.size(); ++i) {
    if (found_[i]) continue;
    std::fprintf(stderr, "\n%s: metric '%s' is %s\n", metrics_[i].where.str().c_str(), metrics_[i].path.c_str(),
                 problem_[i].c_str());
    ok_ = false;
  }
  return ok_;
}

}  // namespace pnlidar::sweep
