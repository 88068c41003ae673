// pnlidar_ros: runs any pnlidar pipeline as a ROS 1 node. The pipeline reads scans through
// sources.ros and publishes through sinks.ros; everything else (online learning, models saved
// and resumed) is as in `pnlidar run`.
//
// Private parameters:
//   ~pipeline      the pipeline file (required)
//   ~set           list of "stage.param=value" overrides, as `pnlidar run --set` (from the
//                  command line one string, the overrides separated by ';')
//   ~model         a model file for every classifier stage (classifiers.*): shorthand for
//                  set <stage>.model=<file>
//   ~output        folder for models, samples, metrics.json (empty: the run writes no files)
//   ~resume        true: continue the run already in ~output (models, samples), if there is one
//   ~seed          overrides the pipeline's seed
//   ~frames        stop after this many frames (0: run until shut down)
//   ~plugin_path   list of further plugin files or folders

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "node_params.h"
#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  // First Ctrl-C: end after this frame, close every stage, write the outputs. Second: now.
  if (g_stop.exchange(true)) std::_Exit(130);
}

using pnlidar::ros_node::NodeOptions;

void print_report(const pnlidar::RunReport& r, const NodeOptions& o) {
  std::fprintf(stderr, "pnlidar_ros: %s after %llu frames in %.1f s\n", r.ok() ? "stopped" : "FAILED",
               static_cast<unsigned long long>(r.frames), r.wall_s);
  if (r.frames_skipped > 0)
    std::fprintf(stderr, "pnlidar_ros: %llu frames skipped after a stage failed; the first: %s\n",
                 static_cast<unsigned long long>(r.frames_skipped), r.skip_errors.front().c_str());
  if (r.frame_timing.calls > 0)
    std::fprintf(stderr, "pnlidar_ros: frame time median %.2f ms, p95 %.2f ms\n", r.frame_timing.median_ms,
                 r.frame_timing.p95_ms);
  if (!o.output.empty()) std::fprintf(stderr, "pnlidar_ros: wrote %s/metrics.json\n", o.output.c_str());
}

// ~model as overrides: <stage>.model=<file> for each stage of the classifier family.
std::vector<std::string> model_overrides(const NodeOptions& o) {
  if (o.model.empty()) return {};
  pnlidar::Diagnostics ignored;  // load_pipeline reports the file's problems
  const pnlidar::PipelineSpec spec = pnlidar::parse_pipeline_file(o.pipeline, ignored);
  std::vector<std::string> sets;
  const std::string model = fs::absolute(o.model).string();
  for (const auto& stage : spec.stages)
    if (stage.type.rfind("classifiers.", 0) == 0) sets.push_back(stage.name + ".model=" + nlohmann::json(model).dump());
  if (sets.empty()) std::fprintf(stderr, "pnlidar_ros: ~model given, but %s has no classifier stage\n", o.pipeline.c_str());
  return sets;
}

int run(const NodeOptions& o) {
  pnlidar::StageRegistry registry;
  pnlidar::LoadOptions load;
  load.sets = model_overrides(o);
  load.sets.insert(load.sets.end(), o.sets.begin(), o.sets.end());
  load.seed = o.seed;
  for (const auto& p : o.plugin_paths) load.plugin_paths.emplace_back(p);
  std::optional<pnlidar::ValidatedPipeline> vp;
  try {
    vp = pnlidar::load_pipeline(o.pipeline, load, registry);
  } catch (const pnlidar::ConfigError& e) {
    std::fprintf(stderr, "%s\n%s: %zu error(s); nothing ran\n", e.what(), o.pipeline.c_str(), e.diagnostics().size());
    return 2;
  }
  pnlidar::ExecutorOptions exec;
  if (!o.output.empty()) {
    std::error_code ec;
    // A folder that already holds a run is continued: the models and samples it saved are read back.
    exec.resume = o.resume && fs::exists(fs::path(o.output) / "run.json", ec);
    fs::create_directories(o.output, ec);
    if (ec) {
      std::fprintf(stderr, "pnlidar_ros: %s: cannot create the output folder: %s\n", o.output.c_str(),
                   ec.message().c_str());
      return 2;
    }
    exec.output_dir = o.output;
    if (exec.resume) std::fprintf(stderr, "pnlidar_ros: resuming the run in %s\n", o.output.c_str());
  }
  exec.max_frames = o.frames;
  exec.stop = &g_stop;
  pnlidar::Executor executor(std::move(*vp), exec);
  pnlidar::RunReport report = executor.run();
  if (!o.output.empty()) {
    try {
      pnlidar::write_run_outputs(report, o.output);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pnlidar_ros: %s\n", e.what());
      return 1;
    }
  }
  print_report(report, o);
  if (!report.ok()) {
    std::fprintf(stderr, "%s\n", report.error.c_str());
    return report.outcome == pnlidar::RunReport::Outcome::ConfigError ? 2 : 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = pnlidar::ros_node::start_node(argc, argv);
  if (!options) return 2;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const int code = run(*options);
  pnlidar::ros_node::shutdown_node();
  return code;
}
