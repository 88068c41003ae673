#include "pnlidar/testing/stage_harness.h"

#include "../pipeline_internal.h"
#include "../yaml_tree.h"
#include "pnlidar/registry.h"

namespace pnlidar::testing {

struct StageHarness::State {
  StageRegistry registry;
  StageConfig stage;
  std::unique_ptr<Executor> executor;
  std::vector<std::pair<std::string, Packet>> pending;
};

namespace {

// Builds the one-stage pipeline; unwired inputs become graph inputs named after the port.
ValidatedPipeline build(std::string_view yaml, const std::vector<std::filesystem::path>& plugin_paths,
                        StageRegistry& registry, StageConfig& stage_out, Diagnostics& d) {
  ConfigNode node = parse_yaml(std::string(yaml), "<harness>", d);
  if (node.is_map() && !node.find("name")) {
    ConfigNode name;
    name.kind = ConfigNode::Kind::Scalar;
    name.scalar = "stage";
    node.entries.emplace_back("name", name);
    node.key_where.push_back(node.where);
  }
  PipelineSpec spec;
  spec.file = "<harness>";
  spec.dir = std::filesystem::current_path();
  spec.name = "harness";
  if (!node.is_map()) {
    d.add(SourceLocation{"<harness>", 1, 1}, "the stage snippet must be a mapping with at least 'type'");
    return {};
  }
  StageConfig st = read_stage_config(node, 0, d);
  std::size_t known = registry.load_errors().size();
  registry.load_default_plugins();
  for (const auto& p : plugin_paths) registry.load_path(p);
  for (std::size_t i = known; i < registry.load_errors().size(); ++i) d.add(registry.load_errors().items()[i]);
  if (const StageTypeInfo* info = registry.find(st.type)) {
    for (const auto& port : info->contract.inputs()) {
      bool wired = false;
      for (const auto& w : st.inputs) wired = wired || w.port == port.name;
      if (wired) continue;
      st.inputs.push_back(Wire{port.name, port.name, {}});
      spec.graph_inputs.push_back(Wire{"", port.name, {}});
    }
  }
  spec.stages.push_back(st);
  stage_out = st;
  return validate_pipeline(std::move(spec), registry, d);
}

}  // namespace

StageHarness::StageHarness(std::string_view stage_yaml, std::vector<std::filesystem::path> plugin_paths,
                           std::filesystem::path output_dir)
    : StageHarness(stage_yaml, StageHarnessOptions{std::move(plugin_paths), std::move(output_dir), {}}) {}

StageHarness::StageHarness(std::string_view stage_yaml, StageHarnessOptions o) : state_(std::make_unique<State>()) {
  Diagnostics d;
  ValidatedPipeline vp = build(stage_yaml, o.plugin_paths, state_->registry, state_->stage, d);
  if (!d.empty()) throw ConfigError(std::move(d));
  ExecutorOptions options;
  options.output_dir = std::move(o.output_dir);
  state_->executor = std::make_unique<Executor>(std::move(vp), std::move(options));
  for (auto& [port, description] : o.input_descriptions) {
    std::string stream = port;
    for (const auto& w : state_->stage.inputs)
      if (w.port == port) stream = w.stream;
    state_->executor->describe_input(stream, std::move(description));
  }
  state_->executor->open();
}

StageHarness::~StageHarness() = default;

Diagnostics StageHarness::validate(std::string_view stage_yaml, std::vector<std::filesystem::path> plugin_paths) {
  Diagnostics d;
  StageRegistry registry;
  StageConfig st;
  build(stage_yaml, plugin_paths, registry, st, d);
  return d;
}

void StageHarness::push(const std::string& port, Packet p) {
  std::string stream = port;
  for (const auto& w : state_->stage.inputs)
    if (w.port == port) stream = w.stream;
  state_->pending.emplace_back(stream, std::move(p));
}

bool StageHarness::run() {
  auto inputs = std::move(state_->pending);
  state_->pending.clear();
  return state_->executor->tick(inputs);
}

void StageHarness::finish() {
  state_->pending.clear();
  state_->executor->finish();
}

const nlohmann::json& StageHarness::output_description(const std::string& port) const {
  std::string stream = state_->stage.name + "." + port;
  for (const auto& w : state_->stage.outputs)
    if (w.port == port) stream = w.stream;
  return state_->executor->stream_description(stream);
}

Packet StageHarness::output_packet(const std::string& port) const {
  std::string stream = state_->stage.name + "." + port;
  for (const auto& w : state_->stage.outputs)
    if (w.port == port) stream = w.stream;
  return state_->executor->stream(stream);
}

void StageHarness::reset() { state_->executor->reset(); }
void StageHarness::close() { state_->executor->close(); }
nlohmann::json StageHarness::metrics() {
  close();
  return state_->executor->metrics();
}
Executor& StageHarness::executor() { return *state_->executor; }

}  // namespace pnlidar::testing
