#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "commands.h"
#include "pnlidar/executor.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/registry.h"
#include "progress.h"

namespace pnlidar::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  // First Ctrl-C: finish the frame, close every stage, write the outputs. Second: leave now.
  if (g_stop.exchange(true)) std::_Exit(130);
}

// An evaluator's top-level numbers as "key=value", to keep the summary on one screen;
// nested breakdowns (range bands, ...) are in metrics.json.
void flatten_numbers(const nlohmann::json& j, std::vector<std::string>& out) {
  for (auto f = j.begin(); f != j.end(); ++f) {
    if (f.value().is_number_float()) out.push_back(fmt::format("{}={:.4g}", f.key(), f.value().get<double>()));
    else if (f.value().is_number()) out.push_back(fmt::format("{}={}", f.key(), f.value().dump()));
  }
}

// Why nothing could be written into `dir` (created when missing), or "" when it can be. A
// read-only file system or a folder without write permission is found before the run starts
// rather than at its first save.
std::string output_folder_problem(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message());
  const std::filesystem::path probe = dir / fmt::format(".pnlidar-write-check.{}", ::getpid());
  if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    std::filesystem::remove(probe, ec);
    return "";
  }
  return fmt::format("{}: cannot write into the output folder: {}", dir.string(), std::strerror(errno));
}

void print_metrics(const nlohmann::json& metrics) {
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    std::cout << fmt::format("  {} ({}):\n", it.key(), it.value().value("kind", "?"));
    std::vector<std::string> fields;
    flatten_numbers(it.value(), fields);
    std::string line = "   ";
    for (const auto& f : fields) {
      if (line.size() + f.size() > 96) {
        std::cout << line << "\n";
        line = "   ";
      }
      line += " " + f;
    }
    if (line.size() > 3) std::cout << line << "\n";
  }
}

void print_summary(const ValidatedPipeline& vp, const RunReport& r, const std::filesystem::path& output) {
  const char* how = r.outcome == RunReport::Outcome::Completed ? "completed"
                    : r.outcome == RunReport::Outcome::Stopped ? "stopped"
                                                               : "FAILED";
  double fps = r.wall_s > 0 ? double(r.frames) / r.wall_s : 0.0;
  std::cout << fmt::format("\n{}: {} after {} frames in {:.2f} s ({:.1f} frames/s)\n",
                           vp.spec.name.empty() ? vp.spec.file.string() : vp.spec.name, how, r.frames, r.wall_s, fps);
  if (r.frames_skipped > 0)
    std::cout << fmt::format("{} frame{} skipped after a stage failed (execution.on_error: skip_frame); the first: {}\n",
                             r.frames_skipped, r.frames_skipped == 1 ? "" : "s", r.skip_errors.front());
  if (r.frame_timing.calls > 0)
    std::cout << fmt::format("frame latency: median {:.3f} ms, p95 {:.3f} ms, max {:.3f} ms\n",
                             r.frame_timing.median_ms, r.frame_timing.p95_ms, r.frame_timing.max_ms);
  if (r.frame_timing_busy.calls > 0)
    std::cout << fmt::format("  while training in the background ({} frames): median {:.3f} ms, p95 {:.3f} ms, "
                             "max {:.3f} ms\n",
                             r.frame_timing_busy.calls, r.frame_timing_busy.median_ms, r.frame_timing_busy.p95_ms,
                             r.frame_timing_busy.max_ms);
  std::size_t width = 5;
  for (const auto& t : r.timings) width = std::max(width, t.name.size());
  std::cout << fmt::format("\n  {:<{}}  {:<24} {:>7} {:>9} {:>9} {:>9}\n", "stage", width, "type", "calls", "mean ms",
                           "median", "p95");
  for (const auto& t : r.timings)
    std::cout << fmt::format("  {:<{}}  {:<24} {:>7} {:>9.3f} {:>9.3f} {:>9.3f}\n", t.name, width, t.type, t.calls,
                             t.mean_ms, t.median_ms, t.p95_ms);
  if (!r.metrics.empty()) {
    std::cout << "\nmetrics (breakdowns in metrics.json):\n";
    print_metrics(r.metrics);
  }
  if (!output.empty())
    std::cout << fmt::format("\nwrote {}/metrics.json and {}/timings.json\n", output.string(), output.string());
}

}  // namespace

int run_pipeline(const CommonOptions& common, const RunOptions& options) {
  StageRegistry registry;
  LoadOptions load;
  load.sets = options.sets;
  load.seed = options.seed;
  load.plugin_paths = common.plugin_paths;
  std::optional<ValidatedPipeline> vp;
  try {
    vp = options.pipeline_text
             ? load_pipeline_text(*options.pipeline_text, options.pipeline.string(), load, registry)
             : load_pipeline(options.pipeline, load, registry);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n%s: %zu error(s); nothing ran\n", e.what(), options.pipeline.string().c_str(),
                 e.diagnostics().size());
    return kExitConfig;
  }
  if (options.resume) {
    std::error_code ec;
    if (options.output.empty()) {
      std::fprintf(stderr, "--resume continues the run in an --output folder; none was given\n");
      return kExitConfig;
    }
    if (!std::filesystem::is_directory(options.output, ec)) {
      std::fprintf(stderr, "%s: nothing to resume: the folder does not exist\n", options.output.string().c_str());
      return kExitConfig;
    }
  }
  if (!options.output.empty()) {
    if (const std::string problem = output_folder_problem(options.output); !problem.empty()) {
      std::fprintf(stderr, "%s\n%s: nothing ran\n", problem.c_str(), options.pipeline.string().c_str());
      return kExitConfig;
    }
  }

  ProgressBar bar(!options.quiet && ::isatty(STDERR_FILENO));
  std::optional<std::uint64_t> limit = options.frames ? options.frames : vp->spec.frames;
  ExecutorOptions exec;
  exec.output_dir = options.output;
  exec.max_frames = options.frames;
  exec.resume = options.resume;
  exec.stop = &g_stop;
  exec.on_frame = [&](const Progress& p) {
    std::uint64_t expected = p.expected;
    if (limit && (expected == 0 || *limit < expected)) expected = *limit;
    bar.update(p.frames, expected);
  };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  Executor executor(std::move(*vp), exec);
  RunReport report = executor.run();
  bar.finish();

  if (!options.output.empty()) {
    try {
      write_run_outputs(report, options.output);
    } catch (const std::exception& e) {
      // A disk that filled up usually failed a stage first: its error is the cause, say it first.
      if (report.outcome == RunReport::Outcome::RuntimeError) std::fprintf(stderr, "%s\n", report.error.c_str());
      std::fprintf(stderr, "pnlidar: %s\n", e.what());
      return kExitRuntime;
    }
  }
  // Nothing ran after a failed open: the error alone says it, with no empty timing table.
  if (!options.quiet && report.outcome != RunReport::Outcome::ConfigError)
    print_summary(executor.pipeline(), report, options.output);
  switch (report.outcome) {
    case RunReport::Outcome::Completed:
    case RunReport::Outcome::Stopped:
      return kExitOk;
    case RunReport::Outcome::ConfigError:
      std::fprintf(stderr, "%s\n%s: nothing ran\n", report.error.c_str(), options.pipeline.string().c_str());
      return kExitConfig;
    case RunReport::Outcome::RuntimeError:
      std::fprintf(stderr, "%s\n", report.error.c_str());
      return kExitRuntime;
  }
  return kExitRuntime;
}

}  // namespace pnlidar::cli
