#include <set>

#include <fmt/format.h>

#include "sweep_spec.h"

namespace pnlidar::sweep {

namespace {

std::string join_name(const SweepSpec& spec, const Cell& c) {
  std::string name;
  auto add = [&](const std::string& part) { name += (name.empty() ? "" : "__") + part; };
  if (spec.pipelines.size() > 1) add(spec.pipelines[c.pipeline].name);
  for (std::size_t a = 0; a < spec.axes.size(); ++a) add(spec.axes[a].values[c.values[a]].name);
  return name.empty() ? spec.pipelines[c.pipeline].name : name;
}

Cell make_cell(const SweepSpec& spec, std::size_t pipeline, const std::vector<std::size_t>& values) {
  Cell c;
  c.pipeline = pipeline;
  c.values = values;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const AxisValue& v = spec.axes[a].values[values[a]];
    c.sets.insert(c.sets.end(), v.sets.begin(), v.sets.end());
    for (const auto& [k, val] : v.env) c.env[k] = val;
    if (v.seed) c.seed = v.seed;  // a later axis wins, as a later --set does
  }
  c.name = join_name(spec, c);
  return c;
}

// The index of `value` in `axis` ("pipeline" included), or nullopt with a diagnostic.
std::optional<std::size_t> find_value(const SweepSpec& spec, const std::string& axis, const std::string& value,
                                      const SourceLocation& where, Diagnostics& d, std::optional<std::size_t>& axis_index) {
  std::vector<std::string> names;
  if (axis == "pipeline" && spec.pipelines.size() > 1) {
    axis_index.reset();
    for (std::size_t i = 0; i < spec.pipelines.size(); ++i) {
      if (spec.pipelines[i].name == value) return i;
      names.push_back(spec.pipelines[i].name);
    }
  } else {
    std::size_t a = 0;
    while (a < spec.axes.size() && spec.axes[a].name != axis) ++a;
    if (a == spec.axes.size()) {
      for (const auto& ax : spec.axes) names.push_back(ax.name);
      if (spec.pipelines.size() > 1) names.push_back("pipeline");
      d.add(where, fmt::format("no axis named '{}' (axes: {})", axis, fmt::join(names, ", ")));
      return std::nullopt;
    }
    axis_index = a;
    for (std::size_t i = 0; i < spec.axes[a].values.size(); ++i) {
      if (spec.axes[a].values[i].name == value) return i;
      names.push_back(spec.axes[a].values[i].name);
    }
  }
  d.add(where, fmt::format("axis '{}' has no value '{}' (values: {})", axis, value, fmt::join(names, ", ")));
  return std::nullopt;
}

struct Pick {
  std::optional<std::size_t> axis;  // nullopt: the pipeline axis
  std::size_t value;
};

std::vector<Pick> resolve(const SweepSpec& spec, const Selector& s, Diagnostics& d, bool& ok) {
  std::vector<Pick> picks;
  ok = true;
  for (std::size_t i = 0; i < s.picks.size(); ++i) {
    std::optional<std::size_t> axis;
    auto v = find_value(spec, s.picks[i].first, s.picks[i].second, s.where[i], d, axis);
    if (!v) ok = false;
    else picks.push_back({axis, *v});
  }
  return picks;
}

bool matches(const Cell& c, const std::vector<Pick>& picks) {
  for (const Pick& p : picks)
    if (p.axis ? c.values[*p.axis] != p.value : c.pipeline != p.value) return false;
  return true;
}

}  // namespace

std::vector<Cell> expand_cells(const SweepSpec& spec, Diagnostics& d) {
  std::vector<Cell> cells;
  if (spec.pipelines.empty()) return cells;
  for (const Axis& a : spec.axes)
    if (a.values.empty()) return cells;
  std::vector<std::vector<Pick>> excluded;
  for (const Selector& s : spec.exclude) {
    bool ok = false;
    auto picks = resolve(spec, s, d, ok);
    if (ok) excluded.push_back(std::move(picks));
  }
  for (std::size_t p = 0; p < spec.pipelines.size(); ++p) {
    std::vector<std::size_t> idx(spec.axes.size(), 0);
    while (true) {
      Cell c = make_cell(spec, p, idx);
      bool out = false;
      for (const auto& e : excluded) out = out || matches(c, e);
      if (!out) cells.push_back(std::move(c));
      std::size_t a = spec.axes.size();
      while (a > 0 && ++idx[a - 1] == spec.axes[a - 1].values.size()) idx[--a] = 0;
      if (a == 0) break;
    }
  }
  std::set<std::string> names;
  for (const Cell& c : cells) names.insert(c.name);
  for (const Selector& s : spec.include) {
    bool ok = false;
    auto picks = resolve(spec, s, d, ok);
    if (!ok) continue;
    Cell c = make_cell(spec, 0, std::vector<std::size_t>(spec.axes.size(), 0));
    std::vector<bool> given(spec.axes.size(), false);
    bool pipeline_given = spec.pipelines.size() == 1;
    for (const Pick& pk : picks) {
      if (pk.axis) c.values[*pk.axis] = pk.value, given[*pk.axis] = true;
      else c.pipeline = pk.value, pipeline_given = true;
    }
    std::vector<std::string> missing;
    if (!pipeline_given) missing.push_back("pipeline");
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      if (!given[a]) missing.push_back(spec.axes[a].name);
    if (!missing.empty()) {
      d.add(s.at, fmt::format("an include entry names a value for every axis; missing: {}", fmt::join(missing, ", ")));
      continue;
    }
    c = make_cell(spec, c.pipeline, c.values);
    if (names.insert(c.name).second) cells.push_back(std::move(c));
  }
  if (cells.empty() && d.empty()) d.add(SourceLocation{spec.file.string(), 0, 0}, "the sweep has no cells: exclude removes them all");
  return cells;
}

std::string value_name(const SweepSpec& spec, const Cell& c, const std::string& axis) {
  if (axis == "pipeline") return spec.pipelines[c.pipeline].name;
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    if (spec.axes[a].name == axis) return spec.axes[a].values[c.values[a]].name;
  return {};
}

}  // namespace pnlidar::sweep
