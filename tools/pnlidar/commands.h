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
                           const std::vector<std::string>& sets);

struct RunOptions {
  std::filesystem::path pipeline;
  std::vector<std::string> sets;
  std::filesystem::path output;
  std::optional<std::uint64_t> frames;
  bool quiet = false;
};
int run_pipeline(const CommonOptions& common, const RunOptions& options);

}  // namespace pnlidar::cli
