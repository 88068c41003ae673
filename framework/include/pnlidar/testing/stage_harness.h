#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/diagnostics.h"
#include "pnlidar/executor.h"
#include "pnlidar/payload.h"

namespace pnlidar::testing {

// Runs one stage alone, configured from the same YAML as in a pipeline:
//
//   StageHarness h(R"(
//     type: clustering.euclidean
//     params: {tolerance: 0.5}
//   )");
//   h.push("cloud", make_cloud(...));
//   h.run();
//   auto clusters = h.output<ClusterList>("clusters");
//
// Inputs not wired in the snippet are fed by push(); outputs are read back by port name.
// Stage types come from the built-in plugin folder, PNLIDAR_PLUGIN_PATH and `plugin_paths`.
struct StageHarnessOptions {
  std::vector<std::filesystem::path> plugin_paths;
  std::filesystem::path output_dir;
  // What each input port carries, as its producer would announce it in open() (see
  // StageContext::describe_output): for stages that check their inputs when they open.
  std::vector<std::pair<std::string, nlohmann::json>> input_descriptions;
};

class StageHarness {
 public:
  PNLIDAR_API explicit StageHarness(std::string_view stage_yaml,
                                    std::vector<std::filesystem::path> plugin_paths = {},
                                    std::filesystem::path output_dir = {});
  // Opens the stage (throws ConfigError as a pipeline would).
  PNLIDAR_API StageHarness(std::string_view stage_yaml, StageHarnessOptions options);
  PNLIDAR_API ~StageHarness();

  // The configuration problems of a snippet (empty when it is valid).
  PNLIDAR_API static Diagnostics validate(std::string_view stage_yaml,
                                          std::vector<std::filesystem::path> plugin_paths = {});

  PNLIDAR_API void push(const std::string& port, Packet p);
  // Runs one frame with what was pushed; false when the stage (a source) ended.
  PNLIDAR_API bool run();
  // The end of the stream: the stage's finish(), with nothing on its inputs (pushes are
  // dropped). Its outputs are then read back as after run(). No run() may follow.
  PNLIDAR_API void finish();
  PNLIDAR_API Packet output_packet(const std::string& port) const;
  // What the stage announced for output `port` in open() (null if nothing).
  PNLIDAR_API const nlohmann::json& output_description(const std::string& port) const;
  template <PayloadType T>
  std::shared_ptr<const T> output(const std::string& port) const {
    return payload_cast<T>(output_packet(port));
  }
  // Sources: runs until end of stream (at most `max_frames`) and returns what `port` carried
  // in every frame that emitted on it.
  template <PayloadType T>
  std::vector<std::shared_ptr<const T>> run_to_end(const std::string& port, std::size_t max_frames = 1000000) {
    std::vector<std::shared_ptr<const T>> out;
    for (std::size_t i = 0; i < max_frames && run(); ++i)
      if (auto p = output<T>(port)) out.push_back(std::move(p));
    return out;
  }
  PNLIDAR_API void reset();
  PNLIDAR_API void close();
  PNLIDAR_API nlohmann::json metrics();  // closes first (which runs finish() if it has not run)
  PNLIDAR_API Executor& executor();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pnlidar::testing
