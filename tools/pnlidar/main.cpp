// pnlidar: list, describe, validate and run pipelines of plugin stages.

#include <CLI/CLI.hpp>

#include "commands.h"
#include "pnlidar/log.h"
#include "pnlidar/version.h"

int main(int argc, char** argv) {
  using namespace pnlidar::cli;
  CLI::App app{"pnlidar: online learning of 3D LiDAR human detection, as pipelines of plugin stages"};
  app.set_version_flag("--version", PNLIDAR_VERSION_STRING);
  app.require_subcommand(1);
  app.fallthrough();  // --plugin-path and --log-level work after the command too
  CommonOptions common;
  std::string level = "info";
  app.add_option("--plugin-path", common.plugin_paths, "Extra plugin folder or file (repeatable)");
  app.add_option("--log-level", level, "debug, info, warn, error or off")
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "off"}));

  bool json = false;
  auto* plugins = app.add_subcommand("plugins", "List every stage type with its category, library and summary");
  plugins->add_flag("--json", json, "Machine-readable output");

  std::string type;
  auto* describe = app.add_subcommand("describe", "Show a stage type's ports and parameters");
  describe->add_option("type", type, "Stage type, e.g. clustering.adaptive")->required();
  describe->add_flag("--json", json, "Machine-readable output");

  RunOptions run;
  auto* validate = app.add_subcommand("validate", "Check a pipeline without running it");
  validate->add_option("pipeline", run.pipeline, "Pipeline YAML file")->required();
  validate->add_option("--set", run.sets, "Override: <stage>.<param>=<value> or <stage>.type=<type>");
  validate->add_option("--seed", run.seed, "Replace the pipeline's seed");

  auto* runcmd = app.add_subcommand("run", "Run a pipeline");
  runcmd->add_option("pipeline", run.pipeline, "Pipeline YAML file")->required();
  runcmd->add_option("--set", run.sets, "Override: <stage>.<param>=<value> or <stage>.type=<type>");
  runcmd->add_option("--seed", run.seed, "Replace the pipeline's seed (what its stages derive theirs from)");
  runcmd->add_option("--output,-o", run.output, "Folder for metrics.json, timings.json and sink outputs");
  runcmd->add_option("--frames,-n", run.frames, "Stop after this many frames");
  runcmd->add_flag("--quiet,-q", run.quiet, "No progress bar or summary");
  runcmd->add_flag("--resume", run.resume,
                   "Continue the run in --output: stages read back what they saved (samples, models)");

  SimulateOptions sim;
  auto* simulatecmd = app.add_subcommand("simulate", "Render a simulator scenario to PCD files with L-CAS labels, or to a ROS 1 bag");
  simulatecmd->add_option("scenario", sim.scenario, "Scenario file, or the name of a shipped one (e.g. tiny)")->required();
  simulatecmd->add_option("--output,-o", sim.output, "Folder to write PCD files into, or a .bag file (ROS 1: PointCloud2 and /tf)")->required();
  simulatecmd->add_option("--frames,-n", sim.frames, "Frames to render (default: the whole scenario)");
  simulatecmd->add_option("--seed", sim.seed, "Noise seed");
  simulatecmd->add_option("--sensor", sim.sensor, "vlp16, hdl32e, hdl64e, os1-64 or os1-128 (default: the scenario's)");
  simulatecmd->add_flag("--quiet,-q", sim.quiet, "No progress bar or summary");

  ConvertOptions conv;
  auto* convertcmd = app.add_subcommand("convert", "Read any supported input and write PCD files with L-CAS labels, or a ROS 1 bag");
  convertcmd->add_option("input", conv.input, "A PCD folder or file, a KITTI folder, a .pcap or a .bag")->required();
  convertcmd->add_option("--output,-o", conv.output, "Folder to write PCD files into, or a .bag file (ROS 1: PointCloud2 and /tf)")->required();
  convertcmd->add_option("--format", conv.format, "pcd, kitti, pcap or rosbag (default: from the input)")
      ->check(CLI::IsMember({"pcd", "kitti", "pcap", "rosbag"}));
  convertcmd->add_option("--frames,-n", conv.frames, "Stop after this many frames");
  convertcmd->add_flag("--quiet,-q", conv.quiet, "No progress bar or summary");

  TrainOptions trn;
  auto* traincmd = app.add_subcommand("train", "Train a classifier on a sample file (what sinks.samples writes)");
  traincmd->add_option("samples", trn.samples, "LIBSVM-format samples with their <file>.json sidecar")->required();
  traincmd->add_option("--output,-o", trn.output, "Folder for the model (models/classify/), metrics.json, run.json")
      ->required();
  traincmd->add_option("--classifier", trn.classifier, "svm, random_trees or a full stage type (default: svm)");
  traincmd->add_option("--set", trn.sets, "Classifier parameter: classify.<param>=<value> (e.g. classify.C=4)");
  traincmd->add_flag("--quiet,-q", trn.quiet, "No summary");

  SweepOptions swp;
  auto* sweepcmd = app.add_subcommand("sweep", "Run every cell of a sweep file (pipelines x axes), locally or on Slurm");
  sweepcmd->add_option("sweep", swp.file, "Sweep file (schema pnlidar.sweep/v1)")->required();
  sweepcmd->add_option("--output,-o", swp.output, "Folder for cells/<cell>/ and sweep.json")->required();
  sweepcmd->add_option("--workers,-j", swp.workers, "Cells at once (default: the sweep file's, else the cores)")
      ->check(CLI::Range(1, 4096));
  sweepcmd->add_option("--executor", swp.executor, "local or slurm")->check(CLI::IsMember({"local", "slurm"}));
  sweepcmd->add_flag("--resume", swp.resume, "Skip finished cells; rerun failed, killed and unstarted ones");
  sweepcmd->add_flag("--dry-run", swp.dry_run, "Check the sweep and list its cells and commands; run nothing");
  sweepcmd->add_flag("--quiet,-q", swp.quiet, "No progress line or summary");
  sweepcmd->add_option("--partition", swp.partition, "Slurm partition (over the sweep file's)");
  sweepcmd->add_option("--time", swp.time_limit, "Slurm time limit per cell, e.g. 00:30:00");
  sweepcmd->add_option("--cpus-per-task", swp.cpus_per_task, "Slurm CPUs per cell")->check(CLI::Range(1, 1024));
  sweepcmd->add_option("--sbatch", swp.sbatch, "Extra sbatch flag (repeatable), e.g. --sbatch=--mem=4G");

  ReportOptions rep;
  auto* reportcmd = app.add_subcommand("report", "Tables and plots of a sweep's cells: results.csv, results.md, PNGs");
  reportcmd->add_option("sweep_dir", rep.sweep_dir, "A sweep's --output folder (finished or not)")->required();
  reportcmd->add_option("--output,-o", rep.output, "Where to write (default: the sweep folder)");
  reportcmd->add_flag("--no-plots", rep.no_plots, "Tables only (no matplotlib needed)");

  ViewOptions vw;
  auto* viewcmd = app.add_subcommand("view", "Draw a finished run's saved bird's-eye frames again, without running it");
  viewcmd->add_option("run", vw.run, "A run's --output folder (its sinks.bev had save_scenes: true)")->required();
  viewcmd->add_option("--frame", vw.frame, "One frame, by its number (header.sequence); default: every saved one");
  viewcmd->add_option("--output,-o", vw.output, "Where to write (default: <run>/<bev dir>/view)");
  viewcmd->add_option("--stage", vw.stage, "Which sinks.bev stage (default: the first that saved its frames)");
  viewcmd->add_option("--size", vw.size, "Image side in pixels (default: as drawn)")->check(CLI::Range(64, 8192));
  viewcmd->add_option("--range", vw.range, "Metres from the sensor to the edge (default: as drawn)")
      ->check(CLI::PositiveNumber);
  viewcmd->add_flag("--mp4", vw.mp4, "One MP4 of the frames instead of PNGs");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitConfig;
  }
  pnlidar::LogLevel lv;
  pnlidar::parse_log_level(level, lv);
  if ((run.quiet || sim.quiet || conv.quiet || trn.quiet || swp.quiet) && lv < pnlidar::LogLevel::Warn) lv = pnlidar::LogLevel::Warn;
  pnlidar::set_log_level(lv);

  try {
    if (*plugins) return list_plugins(common, json);
    if (*describe) return describe_stage(common, type, json);
    if (*validate) return validate_pipeline_file(common, run.pipeline, run.sets, run.seed);
    if (*runcmd) return run_pipeline(common, run);
    if (*simulatecmd) return simulate(common, sim);
    if (*convertcmd) return convert(common, conv);
    if (*traincmd) return train(common, trn);
    if (*sweepcmd) return run_sweep(common, swp);
    if (*reportcmd) return report_sweep(rep);
    if (*viewcmd) return view_run(common, vw);
  } catch (const std::exception& e) {
    // Every command handles its own errors; this is the last line of defence.
    std::fprintf(stderr, "pnlidar: %s\n", e.what());
    return kExitRuntime;
  }
  return kExitConfig;
}
