#include <cctype>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "pnlidar/config_node.h"
#include "sweep_spec.h"

namespace pnlidar::sweep {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kTopKeys = {"schema",  "name",    "description", "pipelines", "axes",
                                        "exclude", "include", "metrics",     "workers",   "slurm"};

// Names become folder names and table columns: letters, digits and . _ + - only, and never
// "__", which joins them in a cell's name.
bool good_name(const std::string& s) {
  if (s.empty() || s.find("__") != std::string::npos || s == "." || s == "..") return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '+' || ch == '-'))
      return false;
  return true;
}

bool parse_u64(const ConfigNode& n, std::uint64_t& out) {
  if (!n.is_scalar() || n.quoted || n.scalar.empty()) return false;
  const char* end = n.scalar.data() + n.scalar.size();
  auto [p, ec] = std::from_chars(n.scalar.data(), end, out);
  return ec == std::errc() && p == end;
}

class Parser {
 public:
  Parser(SweepSpec& spec, Diagnostics& d) : spec_(spec), d_(d) {}

  void top(const ConfigNode& root) {
    if (!root.is_map()) {
      d_.add(root.where, "a sweep file is a map with schema, pipelines and axes");
      return;
    }
    for (std::size_t i = 0; i < root.entries.size(); ++i)
      if (!kTopKeys.count(root.entries[i].first))
        d_.add(root.key_where[i], fmt::format("unknown key '{}' (known: schema, name, description, pipelines, axes, "
                                              "exclude, include, metrics, workers, slurm)",
                                              root.entries[i].first));
    const ConfigNode* schema = root.find("schema");
    if (!schema) d_.add(root.where, fmt::format("missing 'schema: {}'", kSweepSchema));
    else if (!schema->is_scalar() || schema->scalar != kSweepSchema)
      d_.add(schema->where, fmt::format("schema '{}' is not {}", schema->scalar, kSweepSchema));
    if (const ConfigNode* n = root.find("name")) spec_.name = text(*n, "name");
    if (const ConfigNode* n = root.find("description")) spec_.description = text(*n, "description");
    if (const ConfigNode* n = root.find("pipelines")) pipelines(*n);
    else d_.add(root.where, "missing 'pipelines': the base pipeline file(s) each cell runs");
    if (const ConfigNode* n = root.find("axes")) axes(*n);
    if (const ConfigNode* n = root.find("exclude")) selectors(*n, "exclude", spec_.exclude);
    if (const ConfigNode* n = root.find("include")) selectors(*n, "include", spec_.include);
    if (const ConfigNode* n = root.find("metrics")) metrics(*n);
    if (const ConfigNode* n = root.find("workers")) {
      std::uint64_t w = 0;
      if (!parse_u64(*n, w) || w < 1 || w > 4096) d_.add(n->where, "workers must be an integer in [1, 4096]");
      else spec_.workers = int(w);
    }
    if (const ConfigNode* n = root.find("slurm")) slurm(*n);
  }

 private:
  std::string text(const ConfigNode& n, const char* what) {
    if (!n.is_scalar()) d_.add(n.where, fmt::format("{} must be a string", what));
    return n.scalar;
  }

  void pipeline(const ConfigNode& n) {
    BasePipeline b;
    b.where = n.where;
    std::string path;
    if (n.is_scalar()) {
      path = n.scalar;
    } else if (n.is_map()) {
      for (std::size_t i = 0; i < n.entries.size(); ++i)
        if (n.entries[i].first != "name" && n.entries[i].first != "path")
          d_.add(n.key_where[i], fmt::format("unknown key '{}' in a pipeline (known: name, path)", n.entries[i].first));
      if (const ConfigNode* p = n.find("path")) path = text(*p, "a pipeline's path");
      else d_.add(n.where, "a pipeline entry needs a path");
      if (const ConfigNode* nm = n.find("name")) b.name = text(*nm, "a pipeline's name");
    } else {
      d_.add(n.where, "a pipeline is a path, or a map with name and path");
      return;
    }
    if (path.empty()) return;
    b.path = fs::path(path).is_absolute() ? fs::path(path) : spec_.dir / path;
    b.path = b.path.lexically_normal();
    if (b.name.empty()) b.name = b.path.stem().string();
    std::error_code ec;
    if (!fs::is_regular_file(b.path, ec)) d_.add(n.where, fmt::format("pipeline '{}': no such file", b.path.string()));
    if (!good_name(b.name))
      d_.add(n.where, fmt::format("pipeline name '{}': use letters, digits and . _ + - (no \"__\")", b.name));
    for (const auto& other : spec_.pipelines)
      if (other.name == b.name) d_.add(n.where, fmt::format("a second pipeline named '{}' (name them)", b.name));
    spec_.pipelines.push_back(std::move(b));
  }

  void pipelines(const ConfigNode& n) {
    if (n.is_sequence()) {
      for (const auto& item : n.items) pipeline(item);
      if (n.items.empty()) d_.add(n.where, "pipelines is empty: name at least one");
    } else {
      pipeline(n);
    }
  }

  void add_override(const ConfigNode& n, AxisValue& v) {
    if (!n.is_scalar() || n.scalar.empty()) {
      d_.add(n.where, "an override is a string <stage>.<param>=<value> or <stage>.type=<type>");
      return;
    }
    SourceLocation at = n.where;
    if (n.quoted) ++at.column;  // columns count from the first character inside the quotes
    v.sets.push_back({n.scalar, at});
  }

  void value_map(const ConfigNode& n, AxisValue& v) {
    for (std::size_t i = 0; i < n.entries.size(); ++i) {
      const auto& [key, node] = n.entries[i];
      if (key == "set") {
        if (node.is_sequence())
          for (const auto& item : node.items) add_override(item, v);
        else add_override(node, v);
      } else if (key == "env") {
        if (!node.is_map()) {
          d_.add(node.where, "env is a map of variable names to values");
          continue;
        }
        for (std::size_t k = 0; k < node.entries.size(); ++k) {
          if (!node.entries[k].second.is_scalar())
            d_.add(node.entries[k].second.where, fmt::format("env {}: the value must be a string", node.entries[k].first));
          v.env[node.entries[k].first] = node.entries[k].second.scalar;
        }
      } else if (key == "seed") {
        std::uint64_t s = 0;
        if (!parse_u64(node, s)) d_.add(node.where, "seed must be a non-negative integer");
        else v.seed = s;
      } else {
        d_.add(n.key_where[i], fmt::format("unknown key '{}' in an axis value (known: set, env, seed)", key));
      }
    }
  }

  AxisValue value(const std::string& name, const SourceLocation& where, const ConfigNode& n) {
    AxisValue v;
    v.name = name;
    v.where = where;
    if (n.is_map()) value_map(n, v);
    else if (n.is_sequence())
      for (const auto& item : n.items) add_override(item, v);
    else if (n.is_scalar()) add_override(n, v);
    // A null value (written "name:" alone) is the base pipeline as it is.
    return v;
  }

  void axis(const std::string& name, const SourceLocation& where, const ConfigNode& n) {
    Axis a;
    a.name = name;
    a.where = where;
    if (!good_name(name)) d_.add(where, fmt::format("axis name '{}': use letters, digits and . _ + - (no \"__\")", name));
    if (name == "pipeline") d_.add(where, "'pipeline' is the axis of the base pipelines; name this one otherwise");
    if (n.is_sequence()) {  // a list of seeds
      a.seeds = true;
      for (const auto& item : n.items) {
        std::uint64_t s = 0;
        if (!parse_u64(item, s)) {
          d_.add(item.where, fmt::format("axis '{}': a list axis holds seeds (integers); write other values as a map "
                                         "of names", name));
          continue;
        }
        AxisValue v;
        v.name = item.scalar;
        v.seed = s;
        v.where = item.where;
        a.values.push_back(std::move(v));
      }
    } else if (n.is_map()) {
      for (std::size_t i = 0; i < n.entries.size(); ++i) {
        if (!good_name(n.entries[i].first))
          d_.add(n.key_where[i], fmt::format("value name '{}': use letters, digits and . _ + - (no \"__\")",
                                             n.entries[i].first));
        a.values.push_back(value(n.entries[i].first, n.key_where[i], n.entries[i].second));
      }
    } else {
      d_.add(n.where, fmt::format("axis '{}' is a map of named values or a list of seeds", name));
    }
    if (a.values.empty()) d_.add(n.where, fmt::format("axis '{}' has no values", name));
    std::set<std::string> seen;
    for (const auto& v : a.values)
      if (!seen.insert(v.name).second) d_.add(v.where, fmt::format("axis '{}': value '{}' twice", name, v.name));
    spec_.axes.push_back(std::move(a));
  }

  void axes(const ConfigNode& n) {
    if (!n.is_map()) {
      d_.add(n.where, "axes is a map: axis name -> its values");
      return;
    }
    for (std::size_t i = 0; i < n.entries.size(); ++i) axis(n.entries[i].first, n.key_where[i], n.entries[i].second);
  }

  void selectors(const ConfigNode& n, const char* what, std::vector<Selector>& out) {
    if (!n.is_sequence()) {
      d_.add(n.where, fmt::format("{} is a list of maps: axis -> value name", what));
      return;
    }
    for (const auto& item : n.items) {
      if (!item.is_map() || item.entries.empty()) {
        d_.add(item.where, fmt::format("an {} entry is a map: axis -> value name", what));
        continue;
      }
      Selector s;
      s.at = item.where;
      for (std::size_t i = 0; i < item.entries.size(); ++i) {
        if (!item.entries[i].second.is_scalar()) {
          d_.add(item.entries[i].second.where, "a value name must be a scalar");
          continue;
        }
        s.picks.emplace_back(item.entries[i].first, item.entries[i].second.scalar);
        s.where.push_back(item.key_where[i]);
      }
      out.push_back(std::move(s));
    }
  }

  void metrics(const ConfigNode& n) {
    if (!n.is_sequence()) {
      d_.add(n.where, "metrics is a list of dotted paths into metrics.json or timings.json");
      return;
    }
    for (const auto& item : n.items) {
      if (!item.is_scalar() || item.scalar.empty() || item.scalar.front() == '.' || item.scalar.back() == '.' ||
          item.scalar.find("..") != std::string::npos)
        d_.add(item.where, fmt::format("metric '{}': a dotted path such as seg_adaptive.precision", item.scalar));
      else spec_.metrics.push_back({item.scalar, item.where});
    }
  }

  void slurm(const ConfigNode& n) {
    if (!n.is_map()) {
      d_.add(n.where, "slurm is a map: partition, time, cpus_per_task, sbatch");
      return;
    }
    for (std::size_t i = 0; i < n.entries.size(); ++i) {
      const auto& [key, v] = n.entries[i];
      if (key == "partition") spec_.slurm.partition = text(v, "slurm.partition");
      else if (key == "time") spec_.slurm.time_limit = text(v, "slurm.time");
      else if (key == "cpus_per_task") {
        std::uint64_t c = 0;
        if (!parse_u64(v, c) || c < 1 || c > 1024) d_.add(v.where, "slurm.cpus_per_task must be an integer in [1, 1024]");
        else spec_.slurm.cpus_per_task = int(c);
      } else if (key == "sbatch") {
        if (v.is_sequence())
          for (const auto& item : v.items) spec_.slurm.sbatch.push_back(text(item, "an sbatch flag"));
        else spec_.slurm.sbatch.push_back(text(v, "an sbatch flag"));
      } else {
        d_.add(n.key_where[i], fmt::format("unknown key '{}' in slurm (known: partition, time, cpus_per_task, sbatch)", key));
      }
    }
  }

  SweepSpec& spec_;
  Diagnostics& d_;
};

}  // namespace

SweepSpec parse_sweep_text(const std::string& text, const std::string& file_label, const fs::path& dir,
                           Diagnostics& diags) {
  SweepSpec spec;
  spec.file = file_label;
  spec.dir = dir;
  ConfigNode root = parse_config_text(text, file_label, diags, true);
  if (!diags.empty()) return spec;
  Parser(spec, diags).top(root);
  return spec;
}

SweepSpec parse_sweep_file(const fs::path& file, Diagnostics& diags) {
  std::ifstream in(file);
  if (!in) {
    diags.add(SourceLocation{file.string(), 0, 0}, "cannot open the sweep file");
    SweepSpec spec;
    spec.file = file;
    return spec;
  }
  std::stringstream text;
  text << in.rdbuf();
  const fs::path dir = fs::absolute(file).parent_path();
  return parse_sweep_text(text.str(), file.string(), dir, diags);
}

}  // namespace pnlidar::sweep
