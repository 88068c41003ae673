// pnlidar: list, describe, validate and run pipelines of plugin stages.

#include <CLI/CLI.hpp>

#include "commands.h"
#include "pnlidar/log.h"
#include "pnlidar/version.h"

namespace {

using namespace pnlidar::cli;

// Every command's options, filled by CLI11, and the subcommands that were given.
struct Commands {
  CommonOptions common;
  std::string level = "info";
  bool json = false;
  std::string type;
  RunOptions run;
  SimulateOptions sim;
  ConvertOptions conv;
  TrainOptions trn;
  SweepOptions swp;
  ReportOptions rep;
  ViewOptions vw;
  CLI::App *plugins = nullptr, *describe = nullptr, *validate = nullptr, *runcmd = nullptr, *simulatecmd = nullptr,
           *convertcmd = nullptr, *traincmd = nullptr, *sweepcmd = nullptr, *reportcmd = nullptr, *viewcmd = nullptr;
};

// What validate and run both take: the pipeline and how to change it.
void add_pipeline_arguments(CLI::App& command, RunOptions& run, const std::string& seed_help) {
  command.add_option("pipeline", run.pipeline, "Pipeline YAML file")->required();
  command.add_option("--set", run.sets, "Override: <stage>.<param>=<value>, <stage>.type=<type> or <stage>.inputs.<port>=<stream>");
  command.add_option("--seed", run.seed, seed_help);
}

// plugins, describe, validate, run.
void add_pipeline_commands(CLI::App& app, Commands& c) {
  bool& json = c.json;
  std::string& type = c.type;
  RunOptions& run = c.run;
  c.plugins = app.add_subcommand("plugins", "List every stage type with its category, library and summary");
  c.plugins->add_flag("--json", json, "Machine-readable output");

  c.describe = app.add_subcommand("describe", "Show a stage type's ports and parameters");
  c.describe->add_option("type", type, "Stage type, e.g. clustering.adaptive")->required();
  c.describe->add_flag("--json", json, "Machine-readable output");

  c.validate = app.add_subcommand("validate", "Check a pipeline without running it");
  add_pipeline_arguments(*c.validate, run, "Replace the pipeline's seed");

  c.runcmd = app.add_subcommand("run", "Run a pipeline");
  add_pipeline_arguments(*c.runcmd, run, "Replace the pipeline's seed (what its stages derive theirs from)");
  c.runcmd->add_option("--output,-o", run.output, "Folder for metrics.json, timings.json and sink outputs");
  c.runcmd->add_option("--frames,-n", run.frames, "Stop after this many frames");
  c.runcmd->add_flag("--quiet,-q", run.quiet, "No progress bar or summary");
  c.runcmd->add_flag("--resume", run.resume,
                     "Continue the run in --output: stages read back what they saved (samples, models)");
}

// simulate, convert, train.
void add_data_commands(CLI::App& app, Commands& c) {
  SimulateOptions& sim = c.sim;
  ConvertOptions& conv = c.conv;
  TrainOptions& trn = c.trn;
  c.simulatecmd = app.add_subcommand("simulate", "Render a simulator scenario to PCD files with L-CAS labels, or to a ROS 1 bag");
  c.simulatecmd->add_option("scenario", sim.scenario, "Scenario file, or the name of a shipped one (e.g. tiny)")->required();
  c.simulatecmd->add_option("--output,-o", sim.output, "Folder to write PCD files into, or a .bag file (ROS 1: PointCloud2 and /tf)")->required();
  c.simulatecmd->add_option("--frames,-n", sim.frames, "Frames to render (default: the whole scenario)");
  c.simulatecmd->add_option("--seed", sim.seed, "Noise seed");
  c.simulatecmd->add_option("--sensor", sim.sensor, "vlp16, hdl32e, hdl64e, os1-64 or os1-128 (default: the scenario's)");
  c.simulatecmd->add_flag("--quiet,-q", sim.quiet, "No progress bar or summary");

  c.convertcmd = app.add_subcommand("convert", "Read any supported input and write PCD files with L-CAS labels, or a ROS 1 bag");
  c.convertcmd->add_option("input", conv.input, "A PCD folder or file, a KITTI folder, a .pcap or a .bag")->required();
  c.convertcmd->add_option("--output,-o", conv.output, "Folder to write PCD files into, or a .bag file (ROS 1: PointCloud2 and /tf)")->required();
  c.convertcmd->add_option("--format", conv.format, "pcd, kitti, pcap or rosbag (default: from the input)")
      ->check(CLI::IsMember({"pcd", "kitti", "pcap", "rosbag"}));
  c.convertcmd->add_option("--frames,-n", conv.frames, "Stop after this many frames");
  c.convertcmd->add_flag("--quiet,-q", conv.quiet, "No progress bar or summary");

  c.traincmd = app.add_subcommand("train", "Train a classifier on a sample file (what sinks.samples writes)");
  c.traincmd->add_option("samples", trn.samples, "LIBSVM-format samples with their <file>.json sidecar")->required();
  c.traincmd->add_option("--output,-o", trn.output, "Folder for the model (models/classify/), metrics.json, run.json")
      ->required();
  c.traincmd->add_option("--classifier", trn.classifier, "svm, random_trees or a full stage type (default: svm)");
  c.traincmd->add_option("--set", trn.sets, "Classifier parameter: classify.<param>=<value> (e.g. classify.C=4)");
  c.traincmd->add_flag("--quiet,-q", trn.quiet, "No summary");
}

// sweep, report, view.
void add_study_commands(CLI::App& app, Commands& c) {
  SweepOptions& swp = c.swp;
  ReportOptions& rep = c.rep;
  ViewOptions& vw = c.vw;
  c.sweepcmd = app.add_subcommand("sweep", "Run every cell of a sweep file (pipelines x axes), locally or on Slurm");
  c.sweepcmd->add_option("sweep", swp.file, "Sweep file (schema pnlidar.sweep/v1)")->required();
  c.sweepcmd->add_option("--output,-o", swp.output, "Folder for cells/<cell>/ and sweep.json")->required();
  c.sweepcmd->add_option("--workers,-j", swp.workers, "Cells at once (default: the sweep file's, else the cores)")
      ->check(CLI::Range(1, 4096));
  c.sweepcmd->add_option("--executor", swp.executor, "local or slurm")->check(CLI::IsMember({"local", "slurm"}));
  c.sweepcmd->add_flag("--resume", swp.resume, "Skip finished cells; rerun failed, killed and unstarted ones");
  c.sweepcmd->add_flag("--dry-run", swp.dry_run, "Check the sweep and list its cells and commands; run nothing");
  c.sweepcmd->add_flag("--quiet,-q", swp.quiet, "No progress line or summary");
  c.sweepcmd->add_option("--partition", swp.partition, "Slurm partition (over the sweep file's)");
  c.sweepcmd->add_option("--time", swp.time_limit, "Slurm time limit per cell, e.g. 00:30:00");
  c.sweepcmd->add_option("--cpus-per-task", swp.cpus_per_task, "Slurm CPUs per cell")->check(CLI::Range(1, 1024));
  c.sweepcmd->add_option("--sbatch", swp.sbatch, "Extra sbatch flag (repeatable), e.g. --sbatch=--mem=4G");

  c.reportcmd = app.add_subcommand("report", "Tables and plots of a sweep's cells: results.csv, results.md, PNGs");
  c.reportcmd->add_option("sweep_dir", rep.sweep_dir, "A sweep's --output folder (finished or not)")->required();
  c.reportcmd->add_option("--output,-o", rep.output, "Where to write (default: the sweep folder)");
  c.reportcmd->add_flag("--no-plots", rep.no_plots, "Tables only (no matplotlib needed)");

  c.viewcmd = app.add_subcommand("view", "Draw a finished run's saved bird's-eye frames again, without running it");
  c.viewcmd->add_option("run", vw.run, "A run's --output folder (its sinks.bev had save_scenes: true)")->required();
  c.viewcmd->add_option("--frame", vw.frame, "One frame, by its number (header.sequence); default: every saved one");
  c.viewcmd->add_option("--output,-o", vw.output, "Where to write (default: <run>/<bev dir>/view)");
  c.viewcmd->add_option("--stage", vw.stage, "Which sinks.bev stage (default: the first that saved its frames)");
  c.viewcmd->add_option("--size", vw.size, "Image side in pixels (default: as drawn)")->check(CLI::Range(64, 8192));
  c.viewcmd->add_option("--range", vw.range, "Metres from the sensor to the edge (default: as drawn)")
      ->check(CLI::PositiveNumber);
  c.viewcmd->add_flag("--mp4", vw.mp4, "One MP4 of the frames instead of PNGs");
}

int dispatch(const Commands& c) {
  if (*c.plugins) return list_plugins(c.common, c.json);
  if (*c.describe) return describe_stage(c.common, c.type, c.json);
  if (*c.validate) return validate_pipeline_file(c.common, c.run.pipeline, c.run.sets, c.run.seed);
  if (*c.runcmd) return run_pipeline(c.common, c.run);
  if (*c.simulatecmd) return simulate(c.common, c.sim);
  if (*c.convertcmd) return convert(c.common, c.conv);
  if (*c.traincmd) return train(c.common, c.trn);
  if (*c.sweepcmd) return run_sweep(c.common, c.swp);
  if (*c.reportcmd) return report_sweep(c.rep);
  if (*c.viewcmd) return view_run(c.common, c.vw);
  return kExitConfig;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pnlidar: online learning of 3D LiDAR human detection, as pipelines of plugin stages"};
  app.set_version_flag("--version", PNLIDAR_VERSION_STRING);
  app.require_subcommand(1);
  app.fallthrough();  // --plugin-path and --log-level work after the command too
  Commands c;
  app.add_option("--plugin-path", c.common.plugin_paths, "Extra plugin folder or file (repeatable)");
  app.add_option("--log-level", c.level, "debug, info, warn, error or off")
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "off"}));
  add_pipeline_commands(app, c);
  add_data_commands(app, c);
  add_study_commands(app, c);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitConfig;
  }
  pnlidar::LogLevel lv;
  pnlidar::parse_log_level(c.level, lv);
  const bool quiet = c.run.quiet || c.sim.quiet || c.conv.quiet || c.trn.quiet || c.swp.quiet;
  if (quiet && lv < pnlidar::LogLevel::Warn) lv = pnlidar::LogLevel::Warn;
  pnlidar::set_log_level(lv);

  try {
    return dispatch(c);
  } catch (const std::exception& e) {
    // Every command handles its own errors; this is the last line of defence.
    std::fprintf(stderr, "pnlidar: %s\n", e.what());
    return kExitRuntime;
  }
}
