// Reading a pipeline file into a PipelineSpec: structure and value shapes only.

#include <cctype>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "pipeline_internal.h"
#include "pnlidar/pipeline.h"
#include "yaml_tree.h"

namespace pnlidar {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"schema", "name",   "description", "extends", "set", "seed",
                                           "frames", "execution", "plugin_paths", "inputs", "stages"};
constexpr int kMaxExtendsDepth = 8;
const std::vector<std::string> kStageKeys = {"name", "type", "inputs", "outputs", "params", "resources"};
const std::vector<std::string> kExecutionKeys = {"deterministic", "workers", "on_error"};

std::string kind_name(const ConfigNode& n) {
  switch (n.kind) {
    case ConfigNode::Kind::Null: return "nothing";
    case ConfigNode::Kind::Scalar: return "a value";
    case ConfigNode::Kind::Sequence: return "a list";
    case ConfigNode::Kind::Map: return "a mapping";
  }
  return "?";
}

void unknown_key(Diagnostics& d, const SourceLocation& where, const std::string& key,
                 const std::vector<std::string>& known, const std::string& context, const std::string& stage = {}) {
  std::string hint = did_you_mean(key, known);
  std::string msg = fmt::format("unknown key '{}' in {}", key, context);
  if (!hint.empty()) msg += fmt::format("; did you mean '{}'?", hint);
  else msg += fmt::format(" (known keys: {})", fmt::join(known, ", "));
  d.add(Diagnostic{where, stage, {}, msg});
}

bool parse_u64(const ConfigNode& n, std::uint64_t& out) {
  if (!n.is_scalar() || n.scalar.empty()) return false;
  for (char c : n.scalar)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  try {
    out = std::stoull(n.scalar);
  } catch (...) {
    return false;
  }
  return true;
}

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return out = false, true;
  return false;
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

std::vector<Wire> read_wires(const ConfigNode& n, const std::string& what, const StageConfig& st, Diagnostics& d) {
  std::vector<Wire> out;
  if (n.kind == ConfigNode::Kind::Null) return out;
  if (!n.is_map()) {
    d.add(Diagnostic{n.where, st.name, st.type,
                     fmt::format("'{}' must be a mapping of port: stream, not {}", what, kind_name(n))});
    return out;
  }
  for (std::size_t i = 0; i < n.entries.size(); ++i) {
    const auto& [port, value] = n.entries[i];
    if (!value.is_scalar() || value.scalar.empty()) {
      d.add(Diagnostic{value.where.known() ? value.where : n.key_where[i], st.name, st.type,
                       fmt::format("{}.{} must name a stream", what, port)});
      continue;
    }
    out.push_back(Wire{port, value.scalar, value.where});
  }
  return out;
}

}  // namespace

StageConfig read_stage_config(const ConfigNode& n, std::size_t index, Diagnostics& d) {
  StageConfig st;
  st.where = n.where;
  if (!n.is_map()) {
    d.add(n.where, fmt::format("stages[{}] must be a mapping with name, type, ...; found {}", index, kind_name(n)));
    return st;
  }
  if (const ConfigNode* name = n.find("name"); name && name->is_scalar()) st.name = name->scalar;
  if (const ConfigNode* type = n.find("type"); type && type->is_scalar()) {
    st.type = type->scalar;
    st.type_where = type->where;
  }
  if (st.name.empty()) {
    d.add(n.where, fmt::format("stages[{}] has no 'name'", index));
    st.name = fmt::format("stages[{}]", index);
  } else if (!valid_name(st.name)) {
    d.add(Diagnostic{n.find("name")->where, st.name, st.type,
                     "stage names may use letters, digits, '_' and '-' only"});
  }
  if (st.type.empty()) d.add(Diagnostic{n.where, st.name, {}, "no 'type' given (e.g. type: clustering.adaptive)"});
  for (std::size_t i = 0; i < n.entries.size(); ++i) {
    const auto& [key, value] = n.entries[i];
    if (key == "inputs") st.inputs = read_wires(value, key, st, d);
    else if (key == "outputs") st.outputs = read_wires(value, key, st, d);
    else if (key == "resources") st.resources = read_wires(value, key, st, d);
    else if (key == "params") {
      if (value.is_map()) st.params = value;
      else if (value.kind != ConfigNode::Kind::Null)
        d.add(Diagnostic{value.where, st.name, st.type, "'params' must be a mapping of name: value"});
    } else if (key != "name" && key != "type") {
      unknown_key(d, n.key_where[i], key, kStageKeys, "a stage", st.name);
    }
  }
  if (!st.params.is_map()) {
    st.params.kind = ConfigNode::Kind::Map;
    st.params.where = st.where;
  }
  return st;
}

// One <stage>.<param>=<value> (or <stage>.type=<type>, <stage>.inputs.<port>=<stream>) written at `at`.

namespace {

PipelineSpec parse_pipeline_text_at(const std::string& text, const std::string& file_label, const fs::path& dir,
                                    Diagnostics& d, int depth);

PipelineSpec parse_pipeline_file_at(const fs::path& file, Diagnostics& d, int depth, const SourceLocation& from) {
  std::error_code ec;
  // A directory opens as an empty stream, which would read as an empty pipeline of that name.
  const bool directory = fs::is_directory(file, ec);
  std::ifstream in;
  if (!directory) in.open(file, std::ios::binary);
  if (directory || !in) {
    std::string why = directory ? "it is a directory" : fs::exists(file, ec) ? "cannot be read" : "no such file";
    if (from.known()) d.add(from, fmt::format("cannot open the pipeline it extends, {}: {}", file.string(), why));
    else d.add(SourceLocation{file.string(), 0, 0}, "cannot open pipeline: " + why);
    PipelineSpec spec;
    spec.file = file;
    return spec;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  fs::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  return parse_pipeline_text_at(ss.str(), file.string(), dir, d, depth);
}

// `extends: base.yaml`: start from the base pipeline; this file's keys replace the base's,
// its stages are added, and its `set:` entries change the base's stages like --set does.
void read_base(const ConfigNode& root, PipelineSpec& spec, Diagnostics& d, int depth) {
  const ConfigNode* base = root.find("extends");
  if (!base) return;
  if (!base->is_scalar() || base->scalar.empty()) {
    d.add(base->where, "'extends' must be the path of another pipeline file");
    return;
  }
  if (depth >= kMaxExtendsDepth) {
    d.add(base->where, fmt::format("'extends' goes {} files deep: is there a cycle?", kMaxExtendsDepth));
    return;
  }
  fs::path path(base->scalar);
  if (path.is_relative()) path = spec.dir / path;
  PipelineSpec b = parse_pipeline_file_at(path.lexically_normal(), d, depth + 1, base->where);
  b.file = spec.file;
  b.dir = spec.dir;
  spec = std::move(b);
}

void add_own_stages(PipelineSpec& spec, std::vector<StageConfig> own, Diagnostics& d) {
  for (auto& st : own) {
    bool taken = false;
    for (const auto& existing : spec.stages)
      if (existing.name == st.name && !st.name.empty()) {
        d.add(Diagnostic{st.where, st.name, {},
                         fmt::format("stage '{}' is already in the pipeline this one extends ({}); change it "
                                     "with 'set:' instead", st.name, existing.where.str())});
        taken = true;
      }
    if (!taken) spec.stages.push_back(std::move(st));
  }
}

void check_schema(const ConfigNode& root, const SourceLocation& top, Diagnostics& d) {
  const ConfigNode* schema = root.find("schema");
  if (!schema) d.add(top, fmt::format("missing 'schema: {}'", kPipelineSchema));
  else if (!schema->is_scalar() || schema->scalar != kPipelineSchema)
    d.add(schema->where, fmt::format("unsupported schema '{}'; this framework reads '{}'", schema->scalar,
                                     kPipelineSchema));
}

void read_execution(const ConfigNode& v, PipelineSpec& spec, Diagnostics& d) {
  if (!v.is_map()) {
    d.add(v.where, "'execution' must be a mapping (deterministic, workers, on_error)");
    return;
  }
  for (std::size_t j = 0; j < v.entries.size(); ++j) {
    const auto& [ek, ev] = v.entries[j];
    if (ek == "deterministic") {
      if (!ev.is_scalar() || !parse_bool(ev.scalar, spec.deterministic))
        d.add(ev.where, "execution.deterministic must be true or false");
    } else if (ek == "workers") {
      std::uint64_t w = 0;
      if (!parse_u64(ev, w) || w < 1 || w > 64) d.add(ev.where, "execution.workers must be in [1, 64]");
      else spec.workers = int(w);
    } else if (ek == "on_error") {
      if (ev.is_scalar() && ev.scalar == "fail") spec.on_error = PipelineSpec::OnError::Fail;
      else if (ev.is_scalar() && ev.scalar == "skip_frame") spec.on_error = PipelineSpec::OnError::SkipFrame;
      else d.add(ev.where, "execution.on_error must be fail or skip_frame");
    } else {
      unknown_key(d, v.key_where[j], ek, kExecutionKeys, "'execution'");
    }
  }
}

void read_plugin_paths(const ConfigNode& v, const fs::path& dir, PipelineSpec& spec, Diagnostics& d) {
  if (!v.is_sequence()) {
    d.add(v.where, "'plugin_paths' must be a list of folders or plugin files");
    return;
  }
  for (const auto& item : v.items) {
    if (!item.is_scalar()) {
      d.add(item.where, "plugin_paths entries must be paths");
      continue;
    }
    fs::path p(item.scalar);
    spec.plugin_paths.emplace_back(p.is_absolute() ? p : dir / p, item.where);
  }
}

void read_graph_inputs(const ConfigNode& v, PipelineSpec& spec, Diagnostics& d) {
  if (!v.is_sequence()) {
    d.add(v.where, "'inputs' must be a list of stream names fed from outside");
    return;
  }
  for (const auto& item : v.items) {
    if (item.is_scalar() && !item.scalar.empty()) spec.graph_inputs.push_back(Wire{"", item.scalar, item.where});
    else d.add(item.where, "'inputs' entries must be stream names");
  }
}

void read_stage_list(const ConfigNode& v, std::vector<StageConfig>& stages, Diagnostics& d) {
  if (!v.is_sequence()) {
    d.add(v.where, "'stages' must be a list");
    return;
  }
  for (std::size_t s = 0; s < v.items.size(); ++s) stages.push_back(read_stage_config(v.items[s], s, d));
}

// What a file's own top-level keys say; `extends` and its base were read before.
struct OwnEntries {
  std::vector<StageConfig> stages;
  const ConfigNode* sets = nullptr;  // the `set:` list, applied after the stages are merged
};

OwnEntries read_top_level(const ConfigNode& root, const fs::path& dir, bool extends, PipelineSpec& spec, Diagnostics& d) {
  OwnEntries own;
  for (std::size_t i = 0; i < root.entries.size(); ++i) {
    const auto& [key, v] = root.entries[i];
    const SourceLocation& kw = root.key_where[i];
    if (key == "schema" || key == "extends") continue;
    if (key == "set") {
      if (!v.is_sequence()) d.add(v.where, "'set' must be a list of <stage>.<param>=<value> entries");
      else if (!extends) d.add(kw, "'set' changes the pipeline named by 'extends', and there is none");
      else own.sets = &v;
    } else if (key == "name") {
      spec.name = v.scalar;
    } else if (key == "description") {
      spec.description = v.scalar;
    } else if (key == "seed") {
      if (!parse_u64(v, spec.seed)) d.add(v.where, "seed must be a non-negative integer");
    } else if (key == "frames") {
      std::uint64_t f = 0;
      if (!parse_u64(v, f)) d.add(v.where, "frames must be a non-negative integer");
      else spec.frames = f;
    } else if (key == "execution") {
      read_execution(v, spec, d);
    } else if (key == "plugin_paths") {
      read_plugin_paths(v, dir, spec, d);
    } else if (key == "inputs") {
      read_graph_inputs(v, spec, d);
    } else if (key == "stages") {
      read_stage_list(v, own.stages, d);
    } else {
      unknown_key(d, kw, key, kTopKeys, "the pipeline");
    }
  }
  return own;
}

PipelineSpec parse_pipeline_text_at(const std::string& text, const std::string& file_label, const fs::path& dir,
                                    Diagnostics& d, int depth) {
  PipelineSpec spec;
  spec.file = file_label;
  spec.dir = dir;
  std::size_t before = d.size();
  ConfigNode root = parse_yaml(text, file_label, d);
  if (d.size() > before && root.kind == ConfigNode::Kind::Null) return spec;
  SourceLocation top{file_label, 1, 1};
  if (!root.is_map()) {
    d.add(top, "a pipeline must be a mapping with 'schema' and 'stages'");
    return spec;
  }
  check_schema(root, top, d);
  read_base(root, spec, d, depth);
  const bool extends = root.find("extends") != nullptr;
  OwnEntries own = read_top_level(root, dir, extends, spec, d);
  if (extends) add_own_stages(spec, std::move(own.stages), d);
  else {
    spec.stages = std::move(own.stages);
    if (!root.find("stages")) d.add(top, "missing 'stages'");
  }
  if (own.sets)
    for (const auto& item : own.sets->items) {
      if (!item.is_scalar()) d.add(item.where, "'set' entries must be <stage>.<param>=<value>");
      else apply_override(spec, item.scalar, item.where, d);
    }
  return spec;
}

}  // namespace

PipelineSpec parse_pipeline_text(const std::string& text, const std::string& file_label, const fs::path& dir,
                                 Diagnostics& d) {
  return parse_pipeline_text_at(text, file_label, dir, d, 0);
}

PipelineSpec parse_pipeline_file(const fs::path& file, Diagnostics& d) {
  return parse_pipeline_file_at(file, d, 0, SourceLocation{});
}

void apply_overrides(PipelineSpec& spec, const std::vector<std::string>& sets, Diagnostics& d) {
  for (std::size_t i = 0; i < sets.size(); ++i) {
    spec.overrides.push_back(sets[i]);
    apply_override(spec, sets[i], SourceLocation{fmt::format("--set[{}]", i + 1), 1, 1}, d);
  }
}

namespace {

// <stage>.inputs.<port>=<stream>: feeds the port from another stream (or a port the stage did
// not use yet), so that a pipeline extending another can put a stage in front of one.
void rewire_input(StageConfig& target, const std::string& port, const std::string& stream,
                  const SourceLocation& port_at, const SourceLocation& stream_at, Diagnostics& d) {
  if (port.empty() || port.find('.') != std::string::npos) {
    d.add(Diagnostic{port_at, target.name, target.type, "inputs.<port> names one input port"});
    return;
  }
  if (stream.empty()) {
    d.add(Diagnostic{stream_at, target.name, target.type, fmt::format("inputs.{} must name a stream", port)});
    return;
  }
  for (auto& wire : target.inputs)
    if (wire.port == port) {
      wire.stream = stream, wire.where = stream_at;
      return;
    }
  target.inputs.push_back(Wire{port, stream, stream_at});
}

}  // namespace

void apply_override(PipelineSpec& spec, const std::string& arg, const SourceLocation& at, Diagnostics& d) {
  const std::string label = at.file;
  const int col0 = at.column - 1;
  auto eq = arg.find('=');
  auto dot = arg.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    d.add(at, fmt::format("'{}' is not of the form <stage>.<param>=<value>, <stage>.type=<type> or "
                          "<stage>.inputs.<port>=<stream>", arg));
    return;
  }
  std::string stage = arg.substr(0, dot);
  std::string key = arg.substr(dot + 1, eq - dot - 1);
  std::string value = arg.substr(eq + 1);
  SourceLocation key_at{label, at.line, col0 + int(dot) + 2};
  SourceLocation value_at{label, at.line, col0 + int(eq) + 2};
  StageConfig* target = nullptr;
  for (auto& st : spec.stages)
    if (st.name == stage) target = &st;
  if (!target) {
    std::vector<std::string> names;
    for (auto& st : spec.stages) names.push_back(st.name);
    std::string hint = did_you_mean(stage, names);
    d.add(at,
          fmt::format("no stage named '{}' in {}{}", stage, spec.file.string(),
                      hint.empty() ? fmt::format(" (stages: {})", fmt::join(names, ", "))
                                   : fmt::format("; did you mean '{}'?", hint)));
    return;
  }
  if (key == "type") {
    target->type = value;
    target->type_where = value_at;
    target->type_overridden = true;
    return;
  }
  if (key.starts_with("inputs.")) {
    rewire_input(*target, key.substr(7), value, key_at, value_at, d);
    return;
  }
  if (key.starts_with("params.")) key = key.substr(7);
  if (key.empty()) {
    d.add(key_at, "no parameter name given");
    return;
  }
  ConfigNode node = parse_yaml_value(value, value_at, d);
  node.where = value_at;
  bool replaced = false;
  for (auto& [k, v] : target->params.entries)
    if (k == key) v = node, replaced = true;
  if (!replaced) {
    target->params.entries.emplace_back(key, node);
    target->params.key_where.push_back(key_at);
  }
}

}  // namespace pnlidar
