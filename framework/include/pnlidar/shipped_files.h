#pragma once

// Files shipped with pnlidar (scenarios, pipelines) found by name, so that `scenario: tiny`
// works in the source tree and against an installed pnlidar alike.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pnlidar/export.h"

namespace pnlidar {

// The folders of shipped pipelines, in the order they are searched: the installed
// <datadir>/pnlidar/pipelines beside this framework library, then the pipelines/ folder of
// the source tree it was built from. Only folders that exist are listed.
PNLIDAR_API std::vector<std::filesystem::path> shipped_pipeline_dirs();

// The shipped file <folder>/<name> (with `extension` added when the name has none), e.g.
// ("scenarios", "tiny", ".yaml"); nullopt when no shipped folder has it.
PNLIDAR_API std::optional<std::filesystem::path> find_shipped_file(const std::string& folder, const std::string& name,
                                                                   const std::string& extension);

// The names (without extension) of the shipped files of a folder, sorted, for messages.
PNLIDAR_API std::vector<std::string> shipped_file_names(const std::string& folder, const std::string& extension);

}  // namespace pnlidar
