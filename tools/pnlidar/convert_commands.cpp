// `pnlidar simulate` and `pnlidar convert`: a source stage into sinks.pcd, as a pipeline
// made on the fly, so they get the same validation, messages and plugins as `run`.

#include <cstdio>
#include <algorithm>
#include <fstream>
#include <map>
#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "commands.h"
#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "pnlidar/shipped_files.h"
#include "pnlidar/types/point_cloud.h"
#include "progress.h"

namespace pnlidar::cli {

namespace {

namespace fs = std::filesystem;

// YAML-quotes a path or name for the generated pipeline.

// Sources without ground truth (raw sensor captures) leave the sink's truth input unwired.
// An output ending in .bag is a ROS 1 bag (sinks.rosbag: PointCloud2 and the pose as /tf),
// anything else a folder of PCD files with L-CAS labels (sinks.pcd).
std::string conversion_pipeline(const std::string& name, std::uint64_t seed, const std::string& source_type,
                                const std::string& source_params, bool with_truth, const fs::path& output) {
  const bool bag = output.extension() == ".bag";
  const std::string sink = bag ? "sinks.rosbag" : "sinks.pcd";
  const std::string inputs = bag ? "cloud: source.cloud" : fmt::format("cloud: source.cloud{}", with_truth ? ", truth: source.truth" : "");
  const std::string params = bag ? "file: " + yaml_quoted(fs::absolute(output).string()) : std::string("dir: \".\"");
  return fmt::format(R"(schema: pnlidar.pipeline/v1
name: {}
seed: {}
stages:
  - name: source
    type: {}
    params: {{{}}}
  - name: write
    type: {}
    inputs: {{{}}}
    params: {{{}}}
)",
                     name, seed, source_type, source_params, sink, inputs, params);
}

// A file cut short (a capture that crashed) is read up to the cut: the source says so in its
// metrics, and the command says it once more at the end, with exit code 0.
void warn_if_incomplete(const Executor& executor, const std::string& label, std::uint64_t written) {
  const nlohmann::json metrics = executor.metrics();
  const auto source = metrics.find("source");
  if (source == metrics.end() || !source->value("incomplete", false)) return;
  std::fprintf(stderr, "%s: warning: the input is incomplete (cut short at byte %s); the %llu frames before the cut "
               "were written\n", label.c_str(), source->value("truncated_at_byte", nlohmann::json("?")).dump().c_str(),
               static_cast<unsigned long long>(written));
}

// Runs source -> sinks.pcd frame by frame and writes <output>/index.csv with the point
// count of every frame written; or source -> sinks.rosbag into the <output>.bag file.
int run_conversion(const CommonOptions& common, const std::string& label, const std::string& name,
                   std::uint64_t seed, const std::string& source_type, const std::string& source_params,
                   const fs::path& output, std::optional<std::uint64_t> frames, bool quiet) {
  StageRegistry registry;
  LoadOptions load;
  load.plugin_paths = common.plugin_paths;
  registry.load_default_plugins();
  for (const auto& p : common.plugin_paths) registry.load_path(p, SourceLocation{"--plugin-path", 0, 0});
  load.default_plugins = false;
  load.plugin_paths.clear();
  const StageTypeInfo* source = registry.find(source_type);
  bool with_truth = source && source->contract.find_output("truth");
  std::string pipeline = conversion_pipeline(name, seed, source_type, source_params, with_truth, output);
  const bool bag = output.extension() == ".bag";
  std::optional<ValidatedPipeline> vp;
  try {
    vp = load_pipeline_text(pipeline, label, load, registry);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n%s: nothing was written\n", e.what(), label.c_str());
    return kExitConfig;
  }
  std::error_code ec;
  const fs::path folder = bag ? fs::absolute(output).parent_path() : output;
  fs::create_directories(folder, ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create the output folder: %s\n", folder.string().c_str(), ec.message().c_str());
    return kExitConfig;
  }
  ExecutorOptions exec;
  exec.output_dir = bag ? fs::path() : output;
  ProgressBar bar(!quiet && ::isatty(STDERR_FILENO));
  std::uint64_t expected = 0;
  exec.on_frame = [&](const Progress& p) {
    expected = p.expected;
    bar.update(p.frames, frames ? std::min(*frames, p.expected ? p.expected : *frames) : p.expected);
  };
  Executor executor(std::move(*vp), exec);
  std::string index = "frame,sequence,stamp,points\n";
  std::uint64_t written = 0, points = 0;
  try {
    executor.open();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n%s: nothing was written\n", e.what(), label.c_str());
    return kExitConfig;
  }
  int code = kExitOk;
  try {
    while (!frames || written < *frames) {
      if (!executor.tick()) break;
      auto cloud = payload_cast<PointCloud>(executor.stream("source.cloud"));
      if (!cloud) continue;
      index += fmt::format("{},{},{:.9f},{}\n", written, cloud->header.sequence, cloud->header.stamp,
                           cloud->points.size());
      points += cloud->points.size();
      ++written;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = kExitRuntime;
  }
  // Whatever happened, the frames written so far are listed.
  try {
    executor.close();
    if (!bag) write_file_atomically(output / "index.csv", index);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = kExitRuntime;
  }
  bar.finish();
  if (!quiet)
    std::cout << fmt::format("{}: wrote {} frames ({} points) to {}{}\n", label, written, points, output.string(),
                             bag ? "" : " (index.csv lists the points per frame)");
  warn_if_incomplete(executor, label, written);
  return code;
}

// A scenario by path, or by name among the shipped ones; empty (and a message) when neither.
std::optional<fs::path> find_scenario(const std::string& arg) {
  fs::path p(arg);
  if (fs::exists(p)) return fs::absolute(p);
  if (auto shipped = find_shipped_file("scenarios", arg, ".yaml")) return shipped;
  const std::vector<std::string> names = shipped_file_names("scenarios", ".yaml");
  std::string hint = did_you_mean(p.stem().string(), names);
  std::fprintf(stderr, "pnlidar simulate: no scenario file '%s'%s (shipped scenarios: %s)\n", arg.c_str(),
               hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint).c_str(),
               fmt::format("{}", fmt::join(names, ", ")).c_str());
  return std::nullopt;
}

}  // namespace

int simulate(const CommonOptions& common, const SimulateOptions& o) {
  std::optional<fs::path> scenario = find_scenario(o.scenario);
  if (!scenario) return kExitConfig;
  std::string params = "scenario: " + yaml_quoted(scenario->string());
  if (o.frames) params += fmt::format(", frames: {}", *o.frames);
  if (o.seed) params += fmt::format(", seed: {}", *o.seed);
  if (!o.sensor.empty()) params += ", sensor: " + yaml_quoted(o.sensor);
  return run_conversion(common, "simulate " + o.scenario, "simulate", o.seed.value_or(0), "sources.simulator", params,
                        o.output, o.frames, o.quiet);
}

std::string detect_format(const fs::path& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    if (fs::is_directory(input / "velodyne", ec)) return "kitti";
    for (const auto& e : fs::directory_iterator(input, ec))
      if (e.path().extension() == ".pcd") return "pcd";
    return "";
  }
  std::string ext = input.extension().string();
  if (ext == ".pcd") return "pcd";
  if (ext == ".pcap" || ext == ".pcapng") return "pcap";
  if (ext == ".bag") return "rosbag";
  return "";
}

int convert(const CommonOptions& common, const ConvertOptions& o) {
  std::string format = o.format.empty() ? detect_format(o.input) : o.format;
  static const std::map<std::string, std::pair<std::string, std::string>> sources = {
      {"pcd", {"sources.pcd", "path"}},
      {"kitti", {"sources.kitti", "root"}},
      {"pcap", {"sources.pcap", "file"}},
      {"rosbag", {"sources.rosbag", "file"}}};
  auto it = sources.find(format);
  if (it == sources.end()) {
    std::fprintf(stderr,
                 "%s: cannot tell the format (a folder of .pcd files, a KITTI folder with velodyne/, a .pcap "
                 "or a .bag); give --format pcd|kitti|pcap|rosbag\n",
                 o.input.string().c_str());
    return kExitConfig;
  }
  std::string params = it->second.second + ": " + yaml_quoted(fs::absolute(o.input).string());
  return run_conversion(common, "convert " + o.input.string(), "convert", 0, it->second.first, params, o.output,
                        o.frames, o.quiet);
}

}  // namespace pnlidar::cli
