#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pnlidar::cli {

// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitConfig = 2;

struct CommonOptions {
  std::vector<std::filesystem::path> plugin_paths;
};

int list_plugins(const CommonOptions& common, bool json);
int describe_stage(const CommonOptions& common, const std::string& type, bool json);
int validate_pipeline_file(const CommonOptions& common, const std::filesystem::path& file,
                           const std::vector<std::string>& sets, std::optional<std::uint64_t> seed = std::nullopt);

struct RunOptions {
  std::filesystem::path pipeline;
  // When set, the pipeline is this text (made by a command such as `simulate`), and
  // `pipeline` only names it in messages.
  std::optional<std::string> pipeline_text;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;  // replaces the pipeline's `seed:`
  std::filesystem::path output;
  std::optional<std::uint64_t> frames;
  bool quiet = false;
  bool resume = false;  // continue the run in `output`: learned samples and models are read back
};
int run_pipeline(const CommonOptions& common, const RunOptions& options);

struct SimulateOptions {
  std::string scenario;  // a file, or the name of a shipped scenario
  std::filesystem::path output;
  std::optional<std::uint64_t> frames;
  std::optional<std::uint64_t> seed;
  std::string sensor;  // empty: the scenario's
  bool quiet = false;
};
int simulate(const CommonOptions& common, const SimulateOptions& options);

struct ConvertOptions {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string format;  // empty: from what the path holds
  std::optional<std::uint64_t> frames;
  bool quiet = false;
};
int convert(const CommonOptions& common, const ConvertOptions& options);

struct TrainOptions {
  std::filesystem::path samples;  // a LIBSVM-format file with its <file>.json sidecar
  std::filesystem::path output;
  std::string classifier = "svm";  // svm, random_trees or a full stage type
  std::vector<std::string> sets;   // classify.<param>=<value>
  bool quiet = false;
};
int train(const CommonOptions& common, const TrainOptions& options);
struct SweepOptions {
  std::filesystem::path file;    // the sweep file
  std::filesystem::path output;  // cells/<name>/ per cell, sweep.json
  int workers = 0;               // cells at once; 0: the sweep file's, else the number of cores
  std::string executor = "local";  // local or slurm
  bool resume = false, dry_run = false, quiet = false;
  std::string partition, time_limit;  // Slurm, over the sweep file's
  int cpus_per_task = 0;              // Slurm; 0: the sweep file's
  std::vector<std::string> sbatch;    // extra sbatch flags, after the sweep file's
};
int run_sweep(const CommonOptions& common, const SweepOptions& options);

struct ReportOptions {
  std::filesystem::path sweep_dir;
  std::filesystem::path output;  // empty: the sweep folder
  bool no_plots = false;
};
// Runs tools/sweep_report.py (python3 with matplotlib) on a sweep's folder.
int report_sweep(const ReportOptions& options);

struct ViewOptions {
  std::filesystem::path run;      // a run's --output folder
  std::optional<std::uint64_t> frame;  // one frame (header.sequence); none: every saved one
  std::filesystem::path output;   // empty: <run>/<bev dir>/view
  std::string stage;              // which sinks.bev stage; empty: the first that saved its frames
  std::optional<int> size;        // redraw at another size (px) ...
  std::optional<double> range;    // ... or range (m)
  bool mp4 = false;               // one MP4 of the frames instead of PNGs
};
// Draws a finished run's saved bird's-eye frames (sinks.bev save_scenes) without running it.
int view_run(const CommonOptions& common, const ViewOptions& options);

// "pcd", "kitti", "pcap", "rosbag", or "" when the path does not tell.
std::string detect_format(const std::filesystem::path& input);
// A string as a double-quoted YAML scalar, for the pipelines the commands write themselves.
std::string yaml_quoted(const std::string& s);

}  // namespace pnlidar::cli
