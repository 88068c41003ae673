#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pnlidar/config_node.h"
#include "pnlidar/diagnostics.h"
#include "pnlidar/export.h"
#include "pnlidar/params.h"
#include "pnlidar/registry.h"

namespace pnlidar {

// The one schema this framework reads; a pipeline names it in its `schema:` key.
inline constexpr const char* kPipelineSchema = "pnlidar.pipeline/v1";

struct Wire {
  std::string port;
  std::string stream;
  SourceLocation where;  // where the stream name is written
};

struct StageConfig {
  std::string name;
  std::string type;
  SourceLocation where;       // the stage's entry in `stages:`
  SourceLocation type_where;  // its `type:` value
  bool type_overridden = false;  // changed by --set <stage>.type=...
  std::vector<Wire> inputs;
  std::vector<Wire> outputs;
  std::vector<Wire> resources;  // contract resource name -> pipeline-wide resource name
  ConfigNode params;            // a Map (possibly empty)
};

// A pipeline file as written: structure checked, nothing resolved yet.
struct PipelineSpec {
  std::filesystem::path file;  // as given; messages use it verbatim
  std::filesystem::path dir;   // its folder, for relative paths
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::optional<std::uint64_t> frames;  // default frame limit for `run`
  bool deterministic = true;
  int workers = 1;                      // background task threads
  // execution.on_error: what a stage that fails on one frame does to the run. Fail (the
  // default, for experiments: the run stops with the error) or skip the frame (for a robot:
  // the rest of that frame is abandoned, counted and logged, and the next frame runs).
  enum class OnError { Fail, SkipFrame };
  OnError on_error = OnError::Fail;
  std::vector<std::pair<std::filesystem::path, SourceLocation>> plugin_paths;
  std::vector<Wire> graph_inputs;       // streams fed from outside (tests, a ROS node)
  std::vector<std::string> overrides;   // the --set arguments applied, as given
  std::vector<StageConfig> stages;
};

// Reads and checks the structure of a pipeline: YAML syntax, known keys, value shapes.
// ${VAR} and ${VAR:-default} in values are replaced from the environment. Problems are
// added to `diags`; the result holds whatever could be read.
PNLIDAR_API PipelineSpec parse_pipeline_file(const std::filesystem::path& file, Diagnostics& diags);
PNLIDAR_API PipelineSpec parse_pipeline_text(const std::string& text, const std::string& file_label,
                                             const std::filesystem::path& dir, Diagnostics& diags);

// Applies `--set <stage>.<param>=<value>`, `--set <stage>.type=<type>` and
// `--set <stage>.inputs.<port>=<stream>` (values are YAML, so lists work:
// --set f.features=[f1,f2]). Argument i is reported as "--set[i]:1:col".
PNLIDAR_API void apply_overrides(PipelineSpec& spec, const std::vector<std::string>& sets,
                                 Diagnostics& diags);
// One override, written at `at` (a file's `set:` item, a sweep axis value): messages point
// into it, column by column.
PNLIDAR_API void apply_override(PipelineSpec& spec, const std::string& arg, const SourceLocation& at,
                                Diagnostics& diags);

struct ValidatedStage {
  const StageTypeInfo* info = nullptr;
  StageConfig config;
  Params params;
  std::vector<int> input_streams;   // per contract input, -1 if an optional one is unwired
  std::vector<int> output_streams;  // per contract output
  std::vector<int> resources;       // per contract resource, index into resources
};

struct StreamInfo {
  std::string name;
  std::string type;
  int producer = -1;  // index into stages, -1 for a graph input
  std::string producer_port;
};

struct ResourceInfo {
  std::string name;
  std::string type;
};

// A pipeline ready to run: every stage type known, parameters validated and defaulted,
// wiring checked, stages in a topological order (ties kept in file order).
struct ValidatedPipeline {
  PipelineSpec spec;
  std::vector<ValidatedStage> stages;
  std::vector<StreamInfo> streams;
  std::vector<int> graph_inputs;  // stream indices
  std::vector<ResourceInfo> resources;
};

PNLIDAR_API ValidatedPipeline validate_pipeline(PipelineSpec spec, const StageRegistry& registry,
                                                Diagnostics& diags);

struct LoadOptions {
  std::vector<std::string> sets;                       // --set arguments
  std::vector<std::filesystem::path> plugin_paths;     // --plugin-path arguments
  bool default_plugins = true;                         // built-in folder + PNLIDAR_PLUGIN_PATH
  std::optional<std::uint64_t> seed;                   // --seed: replaces the pipeline's `seed:`
};

// Everything from a file to a runnable pipeline: parse, overrides, plugins (built-in
// folder, PNLIDAR_PLUGIN_PATH, the pipeline's plugin_paths), validation. Throws ConfigError
// listing every problem found.
PNLIDAR_API ValidatedPipeline load_pipeline(const std::filesystem::path& file,
                                            const LoadOptions& options, StageRegistry& registry);
PNLIDAR_API ValidatedPipeline load_pipeline_text(const std::string& text, const std::string& file_label,
                                                 const LoadOptions& options, StageRegistry& registry);

}  // namespace pnlidar
