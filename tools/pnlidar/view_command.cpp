// pnlidar view: draws a finished run's saved bird's-eye frames again (sinks.bev with
// save_scenes: true), without running its pipeline: sources.bev_scenes into sinks.bev.

#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"

namespace pnlidar::cli {

namespace fs = std::filesystem;

namespace {

// The scenes folder of the run's first sinks.bev stage that saved them (or of `stage`).
std::optional<fs::path> scenes_of(const fs::path& run, const std::string& stage, std::string& why) {
  std::ifstream in(run / "run.json");
  if (!in) {
    why = fmt::format("{}: not a run folder (no run.json)", run.string());
    return std::nullopt;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    why = fmt::format("{}: unreadable: {}", (run / "run.json").string(), e.what());
    return std::nullopt;
  }
  std::vector<std::string> drawing;
  for (const auto& s : j.value("stages", nlohmann::json::array())) {
    if (s.value("type", "") != "sinks.bev") continue;
    const std::string name = s.value("name", "");
    drawing.push_back(name);
    if (!stage.empty() && name != stage) continue;
    const auto& p = s.value("params", nlohmann::json::object());
    if (p.value("save_scenes", false)) return run / p.value("dir", "bev") / "scenes";
  }
  why = drawing.empty() ? fmt::format("{}: the run has no sinks.bev stage", run.string())
                        : fmt::format("{}: no sinks.bev stage{} kept its frames (give it save_scenes: true); "
                                      "sinks.bev stages: {}",
                                      run.string(), stage.empty() ? "" : " named " + stage, fmt::join(drawing, ", "));
  return std::nullopt;
}

std::string view_pipeline(const fs::path& scenes, const ViewOptions& o) {
  std::string sink = "format: " + std::string(o.mp4 ? "mp4" : "png") + ", dir: '.'";
  if (o.size || o.range) sink += ", saved_style: false";
  if (o.size) sink += fmt::format(", size: {}", *o.size);
  if (o.range) sink += fmt::format(", range: {}", *o.range);
  const std::string range = o.frame ? fmt::format("[{}, {}]", *o.frame, *o.frame) : "[0, -1]";
  return fmt::format(
      "schema: pnlidar.pipeline/v1\nname: view\nstages:\n"
      "  - name: scenes\n    type: sources.bev_scenes\n    params: {{dir: {}, sequence_range: {}}}\n"
      "  - name: view\n    type: sinks.bev\n    inputs: {{scene: scenes.scene}}\n    params: {{{}}}\n",
      yaml_quoted(scenes.string()), range, sink);
}

}  // namespace

int view_run(const CommonOptions& common, const ViewOptions& o) {
  std::string why;
  const auto scenes = scenes_of(o.run, o.stage, why);
  if (!scenes) {
    std::fprintf(stderr, "pnlidar view: %s\n", why.c_str());
    return kExitConfig;
  }
  RunOptions run;
  run.pipeline = "view " + o.run.string();
  run.pipeline_text = view_pipeline(*scenes, o);
  run.output = o.output.empty() ? scenes->parent_path() / "view" : o.output;
  run.quiet = true;
  const int code = run_pipeline(common, run);
  if (code == kExitOk)
    std::printf("%s\n", (o.mp4     ? run.output / "bev.mp4"
                         : o.frame ? run.output / fmt::format("{:06d}.png", *o.frame)
                                   : run.output)
                            .string()
                            .c_str());
  return code;
}

}  // namespace pnlidar::cli
