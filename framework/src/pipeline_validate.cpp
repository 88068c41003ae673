// From a PipelineSpec to a ValidatedPipeline: types, parameters, wiring, schedule.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "pnlidar/log.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/shipped_files.h"

namespace pnlidar {

namespace {

namespace fs = std::filesystem;

struct StageScope {
  Diagnostics& d;
  const StageConfig& st;
  void error(const SourceLocation& where, std::string msg) const {
    d.add(Diagnostic{where.known() ? where : st.where, st.name, st.type, std::move(msg)});
  }
};

bool to_int(const std::string& s, std::int64_t& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 0);
  if (errno != 0 || *end != '\0') return false;
  out = v;
  return true;
}

bool to_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  if (s == ".inf" || s == "inf") return out = HUGE_VAL, true;
  if (s == "-.inf" || s == "-inf") return out = -HUGE_VAL, true;
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (errno == ERANGE || *end != '\0') return false;
  out = v;
  return true;
}

bool to_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return out = false, true;
  return false;
}

std::string shown(const ConfigNode& n) {
  if (n.is_scalar()) return n.scalar;
  if (n.is_sequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < n.items.size(); ++i) s += (i ? ", " : "") + shown(n.items[i]);
    return s + "]";
  }
  if (n.is_map()) return "{...}";
  return "null";
}

// A path relative to `base`; for a parameter that takes shipped files by name, a bare name
// with no file of that name at `base` is looked up among them. An error message when neither.
std::string resolve_path(const std::string& value, const ParamSpec& spec, const fs::path& base, ParamValue& out) {
  const fs::path p(value);
  const fs::path resolved = (p.is_absolute() ? p : base / p).lexically_normal();
  out = resolved.string();
  std::error_code ec;
  if (spec.shipped_folder().empty() || p.has_parent_path() || fs::exists(resolved, ec)) return {};
  if (auto shipped = find_shipped_file(spec.shipped_folder(), value, spec.shipped_extension())) {
    out = shipped->string();
    return {};
  }
  const std::vector<std::string> names = shipped_file_names(spec.shipped_folder(), spec.shipped_extension());
  const std::string hint = did_you_mean(p.stem().string(), names);
  return fmt::format("no file '{}', and no shipped file of that name in pipelines/{}{} (shipped: {})",
                     resolved.string(), spec.shipped_folder(), hint.empty() ? "" : "; did you mean '" + hint + "'?",
                     names.empty() ? "none found" : fmt::format("{}", fmt::join(names, ", ")));
}

// Converts one YAML value to the declared type; an error message when it does not fit.
std::string convert(const ConfigNode& n, const ParamSpec& spec, const fs::path& base, ParamValue& out) {
  auto scalar_as = [&](const ConfigNode& s, ParamType t, ParamValue& v) -> std::string {
    if (!s.is_scalar()) return "expected a single value";
    switch (t) {
      case ParamType::Bool: {
        bool b;
        if (s.quoted || !to_bool(s.scalar, b)) return "expected true or false";
        v = b;
        return {};
      }
      case ParamType::Int: {
        std::int64_t i;
        if (s.quoted || !to_int(s.scalar, i)) return "expected an integer";
        v = i;
        return {};
      }
      case ParamType::Double: {
        double x;
        if (s.quoted || !to_double(s.scalar, x)) return "expected a number";
        v = x;
        return {};
      }
      default:
        v = s.scalar;
        return {};
    }
  };
  switch (spec.type()) {
    case ParamType::Bool:
    case ParamType::Int:
    case ParamType::Double:
    case ParamType::String:
      return scalar_as(n, spec.type(), out);
    case ParamType::Path: {
      if (!n.is_scalar() || n.scalar.empty()) return "expected a path";
      return resolve_path(n.scalar, spec, base, out);
    }
    case ParamType::StringList:
    case ParamType::DoubleList:
    case ParamType::IntList: {
      if (!n.is_sequence()) return "expected a list, e.g. [a, b]";
      ParamType elem = spec.type() == ParamType::StringList ? ParamType::String
                       : spec.type() == ParamType::DoubleList ? ParamType::Double
                                                              : ParamType::Int;
      std::vector<std::string> ss;
      std::vector<double> ds;
      std::vector<std::int64_t> is;
      for (const auto& item : n.items) {
        ParamValue v;
        if (auto e = scalar_as(item, elem, v); !e.empty()) return "element " + shown(item) + ": " + e;
        if (elem == ParamType::String) ss.push_back(std::get<std::string>(v));
        else if (elem == ParamType::Double) ds.push_back(std::get<double>(v));
        else is.push_back(std::get<std::int64_t>(v));
      }
      if (elem == ParamType::String) out = ss;
      else if (elem == ParamType::Double) out = ds;
      else out = is;
      return {};
    }
    case ParamType::IntTable: {
      if (!n.is_sequence()) return "expected a list of lists, e.g. [[0, 10, 1], [50, 10, 2]]";
      std::vector<std::vector<std::int64_t>> rows;
      for (const auto& row : n.items) {
        if (!row.is_sequence()) return "element " + shown(row) + ": expected a list of integers";
        std::vector<std::int64_t> values;
        for (const auto& item : row.items) {
          ParamValue x;
          if (auto e = scalar_as(item, ParamType::Int, x); !e.empty())
            return "element " + shown(row) + ": " + shown(item) + ": " + e;
          values.push_back(std::get<std::int64_t>(x));
        }
        rows.push_back(std::move(values));
      }
      out = std::move(rows);
      return {};
    }
  }
  return "unsupported type";
}

// A parameter's default as an entry; a relative default path is relative to the pipeline file.
Params::Entry default_entry(const ParamSpec& p, const PipelineSpec& spec) {
  ParamValue v = *p.default_val();
  if (p.type() == ParamType::Path) {
    const auto& s = std::get<std::string>(v);
    if (!s.empty() && fs::path(s).is_relative()) v = (spec.dir / s).lexically_normal().string();
  }
  return Params::Entry{std::move(v), {}, true};
}

// What validate_params could not give a stage: parameters whose value was refused, and whether a
// required one is missing altogether.
struct ParamGaps {
  std::vector<std::string> refused;
  bool required_missing = false;
};

ParamGaps validate_params(ValidatedStage& vs, const PipelineSpec& spec, Diagnostics& d) {
  ParamGaps gaps;
  const StageConfig& st = vs.config;
  const Contract& c = vs.info->contract;
  StageScope scope{d, st};
  std::vector<std::string> declared;
  for (const auto& p : c.params()) declared.push_back(p.name());
  const ConfigNode& given = st.params;
  for (std::size_t i = 0; i < given.entries.size(); ++i) {
    const auto& [key, value] = given.entries[i];
    SourceLocation key_at = i < given.key_where.size() ? given.key_where[i] : value.where;
    const ParamSpec* p = c.find_param(key);
    if (!p) {
      if (st.type_overridden && !key_at.file.starts_with("--set")) {
        // The stage was swapped from the command line: the file's parameters were for the
        // old type. Say what is dropped rather than fail the ablation.
        Logger("pipeline").warn("stage '{}' ({}): ignoring params.{} from {} (not a parameter of {})", st.name,
                                st.type, key, key_at.str(), st.type);
        continue;
      }
      std::string hint = did_you_mean(key, declared);
      scope.error(key_at, hint.empty()
                              ? fmt::format("unknown parameter '{}' (parameters: {})", key,
                                            declared.empty() ? "none" : fmt::format("{}", fmt::join(declared, ", ")))
                              : fmt::format("unknown parameter '{}'; did you mean '{}'?", key, hint));
      continue;
    }
    // Paths from --set are relative to where the command runs; from a file, to that file
    // (a pipeline named by `extends` may sit in another folder).
    fs::path base = value.where.file.starts_with("--set") ? fs::current_path() : spec.dir;
    if (!value.where.file.empty() && value.where.file != spec.file.string() && !value.where.file.starts_with("--set"))
      base = fs::path(value.where.file).parent_path();
    ParamValue v;
    if (auto e = convert(value, *p, base, v); !e.empty()) {
      scope.error(value.where, fmt::format("params.{} = {}; {} ({})", key, shown(value), e, to_string(p->type())));
      gaps.refused.push_back(key);
      continue;
    }
    if (auto e = p->check(v); !e.empty()) {
      scope.error(value.where, fmt::format("params.{} = {}; {}", key, shown(value), e));
      gaps.refused.push_back(key);
      continue;
    }
    vs.params.set(key, Params::Entry{std::move(v), value.where, false});
  }
  for (const auto& p : c.params()) {
    if (vs.params.has(p.name()) || given.find(p.name())) continue;
    if (p.is_required()) {
      scope.error(st.where, fmt::format("params.{} is required ({}{}{})", p.name(), to_string(p.type()),
                                        p.unit_text().empty() ? "" : ", " + p.unit_text(),
                                        p.doc_text().empty() ? "" : ": " + p.doc_text()));
      gaps.required_missing = true;
      continue;
    }
    vs.params.set(p.name(), default_entry(p, spec));
  }
  return gaps;
}

// The parameters the stage's own cross-checks see: the refused ones stand in with their defaults,
// so that every other mistake is reported in the same run. Empty when a refused parameter has
// no default.
std::optional<Params> params_for_cross_checks(const ValidatedStage& vs, const ParamGaps& gaps,
                                             const PipelineSpec& spec) {
  Params params = vs.params;
  for (const auto& name : gaps.refused) {
    const ParamSpec* p = vs.info->contract.find_param(name);
    if (!p || !p->default_val()) return std::nullopt;
    params.set(name, default_entry(*p, spec));
  }
  return params;
}

void run_validate_hook(const ValidatedStage& vs, const ParamGaps& gaps, const PipelineSpec& spec, Diagnostics& d) {
  if (!vs.info->validate || gaps.required_missing) return;
  std::optional<Params> params = params_for_cross_checks(vs, gaps, spec);
  if (!params) return;
  const bool substituted = !gaps.refused.empty();
  const auto is_refused = [&](const std::string& name) {
    return std::find(gaps.refused.begin(), gaps.refused.end(), name) != gaps.refused.end();
  };
  StageScope scope{d, vs.config};
  std::vector<ParamIssue> issues;
  detail::Outcome o = vs.info->validate(*params, issues);
  // With defaults standing in, a failing check says nothing about what the user wrote.
  if (!o.ok && !substituted) scope.error({}, "parameter check failed: " + o.message);
  for (const auto& issue : issues) {
    if (is_refused(issue.param)) continue;  // already reported with the value the user gave
    SourceLocation at = vs.config.where;
    std::string msg = issue.message;
    if (!issue.param.empty() && params->has(issue.param)) {
      const auto& e = params->entry(issue.param);
      if (e.where.known()) at = e.where;
      msg = fmt::format("params.{} = {}; {}", issue.param, to_string(e.value), issue.message);
    }
    if (substituted)
      msg += fmt::format(" (checked with the default of params.{} in place of the value refused above)",
                         fmt::join(gaps.refused, ", params."));
    scope.error(at, msg);
  }
}

}  // namespace

namespace {

std::vector<std::string> names_of(const std::deque<PortSpec>& ports) {
  std::vector<std::string> names;
  for (const auto& p : ports) names.push_back(p.name);
  return names;
}

// Wires naming a port the stage type does not have ("output" or "input").
void report_unknown_ports(const StageScope& scope, const std::vector<Wire>& wires, const std::deque<PortSpec>& ports,
                          const char* kind) {
  const std::vector<std::string> names = names_of(ports);
  for (const auto& w : wires) {
    if (std::any_of(ports.begin(), ports.end(), [&](const PortSpec& p) { return p.name == w.port; })) continue;
    const std::string hint = did_you_mean(w.port, names);
    scope.error(w.where, fmt::format("'{}' has no {} '{}'{}", scope.st.type, kind, w.port,
                                     hint.empty() ? fmt::format(" ({}s: {})", kind,
                                                                names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", ")))
                                                  : fmt::format("; did you mean '{}'?", hint)));
  }
}

// The phases of validation, in order: stages and their parameters, the streams their outputs
// make, the inputs bound to them, the shared resources, and the schedule. Every phase reports
// all it finds, so that one run shows every error of the file.
class PipelineValidator {
 public:
  PipelineValidator(PipelineSpec spec, const StageRegistry& registry, Diagnostics& d)
      : spec_(std::move(spec)), registry_(registry), d_(d) {}

  ValidatedPipeline run() && {
    check_stages();
    add_graph_inputs();
    bind_outputs();
    bind_inputs();
    bind_resources();
    schedule();
    vp_.spec = std::move(spec_);
    return std::move(vp_);
  }

 private:
  void check_stages() {
    const std::vector<std::string> known_types = registry_.type_names();
    std::map<std::string, std::size_t> names;
    for (const auto& st : spec_.stages) {
      StageScope scope{d_, st};
      if (auto [it, fresh] = names.emplace(st.name, stages_.size()); !fresh)
        scope.error(st.where, fmt::format("a stage named '{}' already exists (at {})", st.name,
                                          spec_.stages[it->second].where.str()));
      ValidatedStage vs;
      vs.config = st;
      vs.info = registry_.find(st.type);
      if (!vs.info) {
        if (st.type.empty()) continue;
        report_unknown_type(st, known_types);
        // Kept with a null type so that wiring errors elsewhere still show.
        stages_.push_back(ValidatedStage{nullptr, st, {}, {}, {}, {}});
        continue;
      }
      // Every configuration error in one run: the stage's cross-checks run even when some of its
      // parameters were refused, with those parameters' defaults in their place.
      const ParamGaps gaps = validate_params(vs, spec_, d_);
      run_validate_hook(vs, gaps, spec_, d_);
      stages_.push_back(std::move(vs));
    }
  }

  void report_unknown_type(const StageConfig& st, const std::vector<std::string>& known_types) {
    const std::string hint = did_you_mean(st.type, known_types);
    std::string msg = fmt::format("unknown stage type '{}'", st.type);
    if (!hint.empty()) msg += fmt::format("; did you mean '{}'?", hint);
    else if (!known_types.empty())
      msg += " (run 'pnlidar plugins' to list the stage types; check the plugin search path)";
    if (!registry_.load_errors().empty())
      msg += fmt::format(" [{} plugin problem(s) reported above]", registry_.load_errors().size());
    d_.add(Diagnostic{st.type_where.known() ? st.type_where : st.where, st.name, {}, msg});
  }

  int add_stream(StreamInfo info, const SourceLocation& where) {
    const int idx = int(vp_.streams.size());
    stream_index_.emplace(info.name, idx);
    vp_.streams.push_back(std::move(info));
    produced_at_[idx] = where;
    return idx;
  }

  void add_graph_inputs() {
    for (const auto& w : spec_.graph_inputs) {
      if (stream_index_.count(w.stream)) {
        d_.add(w.where, fmt::format("graph input '{}' is listed twice", w.stream));
        continue;
      }
      vp_.graph_inputs.push_back(add_stream(StreamInfo{w.stream, std::string(kAnyPayload), -1, {}}, w.where));
    }
  }

  // Every output makes a stream, in file order: the wired name, else <stage>.<port>.
  void bind_outputs() {
    for (std::size_t si = 0; si < stages_.size(); ++si) {
      ValidatedStage& vs = stages_[si];
      if (!vs.info) continue;
      const StageConfig& st = vs.config;
      StageScope scope{d_, st};
      report_unknown_ports(scope, st.outputs, vs.info->contract.outputs(), "output");
      for (const auto& port : vs.info->contract.outputs()) {
        std::string stream = st.name + "." + port.name;
        SourceLocation at = st.where;
        for (const auto& w : st.outputs)
          if (w.port == port.name) stream = w.stream, at = w.where;
        if (auto it = stream_index_.find(stream); it != stream_index_.end()) {
          scope.error(at, fmt::format("stream '{}' has two producers: output '{}' here and {}", stream, port.name,
                                      first_producer(it->second)));
          vs.output_streams.push_back(it->second);
          continue;
        }
        vs.output_streams.push_back(add_stream(StreamInfo{stream, port.type, int(si), port.name}, at));
      }
    }
  }

  std::string first_producer(int stream) {
    const StreamInfo& first = vp_.streams[std::size_t(stream)];
    if (first.producer < 0) return "the graph's inputs";
    return fmt::format("stage '{}' (output '{}', at {})", stages_[std::size_t(first.producer)].config.name,
                       first.producer_port, produced_at_[stream].str());
  }

  // Each input bound to an existing stream of a matching type; the bindings are the graph's edges.
  void bind_inputs() {
    std::vector<std::string> stream_names;
    for (const auto& s : vp_.streams) stream_names.push_back(s.name);
    deps_.assign(stages_.size(), {});
    for (std::size_t si = 0; si < stages_.size(); ++si) {
      ValidatedStage& vs = stages_[si];
      if (!vs.info) continue;
      StageScope scope{d_, vs.config};
      report_unknown_ports(scope, vs.config.inputs, vs.info->contract.inputs(), "input");
      for (const auto& port : vs.info->contract.inputs())
        vs.input_streams.push_back(bind_input(si, port, scope, stream_names));
    }
  }

  int bind_input(std::size_t si, const PortSpec& port, const StageScope& scope,
                 const std::vector<std::string>& stream_names) {
    const Wire* wire = nullptr;
    for (const auto& w : scope.st.inputs)
      if (w.port == port.name) wire = &w;
    if (!wire) {
      if (!port.optional)
        scope.error(scope.st.where, fmt::format("input '{}' ({}) is not connected; add inputs: {{{}: <stream>}}",
                                                port.name, port.type, port.name));
      return -1;
    }
    auto it = stream_index_.find(wire->stream);
    if (it == stream_index_.end()) {
      const std::string hint = did_you_mean(wire->stream, stream_names);
      scope.error(wire->where, fmt::format("input '{}' reads stream '{}', which no stage produces{}", port.name,
                                           wire->stream, hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)));
      return -1;
    }
    StreamInfo& s = vp_.streams[std::size_t(it->second)];
    if (s.producer < 0 && s.type == kAnyPayload && port.type != kAnyPayload) s.type = port.type;
    if (port.type != kAnyPayload && s.type != kAnyPayload && s.type != port.type) {
      const std::string from = s.producer < 0 ? "a graph input"
                                              : fmt::format("output '{}' of stage '{}'", s.producer_port,
                                                            stages_[std::size_t(s.producer)].config.name);
      scope.error(wire->where, fmt::format("input '{}' expects {} but stream '{}' carries {} (from {})", port.name,
                                           port.type, s.name, s.type, from));
    }
    if (s.producer >= 0) deps_[si].insert(s.producer);
    return it->second;
  }

  // Resources: one pipeline-wide name per binding, one type, at most one publisher.
  void bind_resources() {
    std::map<std::string, int> resource_index;
    std::map<int, std::string> publisher;
    for (auto& vs : stages_) {
      if (!vs.info) continue;
      StageScope scope{d_, vs.config};
      const Contract& c = vs.info->contract;
      for (const auto& w : vs.config.resources)
        if (!c.find_resource(w.port)) scope.error(w.where, fmt::format("'{}' declares no resource '{}'", vs.config.type, w.port));
      for (const auto& r : c.resources()) {
        std::string bound = r.name;
        SourceLocation at = vs.config.where;
        for (const auto& w : vs.config.resources)
          if (w.port == r.name) bound = w.stream, at = w.where;
        auto [it, fresh] = resource_index.emplace(bound, int(vp_.resources.size()));
        if (fresh) vp_.resources.push_back(ResourceInfo{bound, r.type});
        const ResourceInfo& info = vp_.resources[std::size_t(it->second)];
        if (info.type != r.type)
          scope.error(at, fmt::format("resource '{}' is {} here but {} elsewhere", bound, r.type, info.type));
        if (r.publishes) {
          if (auto p = publisher.find(it->second); p != publisher.end())
            scope.error(at, fmt::format("resource '{}' already has a publisher: stage '{}'", bound, p->second));
          else publisher[it->second] = vs.config.name;
        }
        vs.resources.push_back(it->second);
      }
    }
  }

  // Kahn's algorithm, always taking the earliest stage in file order that is ready; then the
  // streams' producers are renumbered to schedule positions.
  void schedule() {
    std::vector<int> order;
    std::vector<bool> placed(stages_.size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      for (std::size_t si = 0; si < stages_.size(); ++si) {
        if (placed[si]) continue;
        if (!std::all_of(deps_[si].begin(), deps_[si].end(), [&](int p) { return placed[std::size_t(p)]; })) continue;
        placed[si] = true;
        order.push_back(int(si));
        progress = true;
        break;
      }
    }
    if (order.size() != stages_.size()) report_cycle(placed);
    std::vector<int> position(stages_.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) position[std::size_t(order[i])] = int(i);
    for (auto& s : vp_.streams)
      if (s.producer >= 0) s.producer = position[std::size_t(s.producer)];
    for (int i : order) vp_.stages.push_back(std::move(stages_[std::size_t(i)]));
  }

  // Walks back along dependencies from an unplaced stage until one repeats: that is a cycle.
  void report_cycle(const std::vector<bool>& placed) {
    std::size_t start = 0;
    while (placed[start]) ++start;
    std::vector<std::size_t> path{start};
    for (std::size_t cur = start;;) {
      std::size_t next = 0;
      for (int p : deps_[cur])
        if (!placed[std::size_t(p)]) next = std::size_t(p);
      if (auto seen = std::find(path.begin(), path.end(), next); seen != path.end()) {
        std::vector<std::string> cycle;
        for (auto it = path.end(); it != seen;) cycle.push_back(stages_[*--it].config.name);
        cycle.push_back(cycle.front());  // data flows producer -> consumer, back to the start
        const StageConfig& at = stages_[next].config;
        d_.add(Diagnostic{at.where, at.name, at.type, fmt::format("the stream graph has a cycle: {}", fmt::join(cycle, " -> "))});
        return;
      }
      path.push_back(next);
      cur = next;
    }
  }

  PipelineSpec spec_;
  const StageRegistry& registry_;
  Diagnostics& d_;
  ValidatedPipeline vp_;
  std::vector<ValidatedStage> stages_;  // in file order, until scheduled
  std::map<std::string, int> stream_index_;
  std::map<int, SourceLocation> produced_at_;
  std::vector<std::set<int>> deps_;  // per stage, the stages whose streams it reads
};

}  // namespace

ValidatedPipeline validate_pipeline(PipelineSpec spec, const StageRegistry& registry, Diagnostics& d) {
  return PipelineValidator(std::move(spec), registry, d).run();
}

namespace {
ValidatedPipeline finish_loading(PipelineSpec spec, Diagnostics d, const LoadOptions& options, StageRegistry& registry) {
  apply_overrides(spec, options.sets, d);
  if (options.seed) spec.seed = *options.seed;
  std::size_t known_errors = registry.load_errors().size();
  if (options.default_plugins) registry.load_default_plugins();
  for (const auto& p : options.plugin_paths) registry.load_path(p, SourceLocation{"--plugin-path", 0, 0});
  for (const auto& [p, where] : spec.plugin_paths) registry.load_path(p, where);
  const auto& load_errors = registry.load_errors().items();
  for (std::size_t i = known_errors; i < load_errors.size(); ++i) d.add(load_errors[i]);
  ValidatedPipeline vp = validate_pipeline(std::move(spec), registry, d);
  if (!d.empty()) throw ConfigError(std::move(d));
  return vp;
}
}  // namespace

ValidatedPipeline load_pipeline(const fs::path& file, const LoadOptions& options, StageRegistry& registry) {
  Diagnostics d;
  PipelineSpec spec = parse_pipeline_file(file, d);
  if (!d.empty() && spec.stages.empty()) throw ConfigError(std::move(d));
  return finish_loading(std::move(spec), std::move(d), options, registry);
}

ValidatedPipeline load_pipeline_text(const std::string& text, const std::string& file_label,
                                     const LoadOptions& options, StageRegistry& registry) {
  Diagnostics d;
  PipelineSpec spec = parse_pipeline_text(text, file_label, fs::current_path(), d);
  if (!d.empty() && spec.stages.empty()) throw ConfigError(std::move(d));
  return finish_loading(std::move(spec), std::move(d), options, registry);
}

}  // namespace pnlidar
