#pragma once

// The executor's per-stage bookkeeping, shared by the executor and the stage contexts.
// Not a public header.

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/log.h"
#include "pnlidar/pipeline.h"
#include "pnlidar/plugin.h"
#include "pnlidar/resources.h"
#include "pnlidar/tasks.h"

namespace pnlidar {

struct StageRuntime {
  const ValidatedStage* stage = nullptr;
  std::unique_ptr<detail::StageHandle> handle;
  Logger log;
  std::uint64_t seed = 0;
  std::filesystem::path output_dir;
  std::filesystem::path pipeline_dir;
  bool deterministic = true;
  TaskQueue* tasks = nullptr;
  std::vector<ResourceCell*> resources;  // per contract resource
  std::vector<Packet>* streams = nullptr;  // the executor's per-frame stream table
  std::vector<nlohmann::json>* descriptions = nullptr;  // per stream, what its producer said at open
  std::vector<bool> emitted;               // per output, this frame
  bool end_of_stream = false;
  bool opened = false;
  std::uint64_t* expected_frames = nullptr;
  const std::atomic<bool>* stop = nullptr;
  bool resume = false;
  std::vector<float> durations_ms;
  std::vector<std::uint32_t> duration_frames;  // the frame of each duration (skipped frames have none)

  const Contract& contract() const { return stage->info->contract; }
  const std::string& name() const { return stage->config.name; }
  const std::string& type() const { return stage->config.type; }
};

}  // namespace pnlidar
