#pragma once

// Test rows written as a samples file for `training_samples` (pnlidar::sample_files: LIBSVM
// text and its "<file>.json" sidecar). Header-only; for test executables.

#include <cstdint>
#include <filesystem>
#include <string>

#include "pnlidar/learning/sample_files.h"
#include "pnlidar/testing/scratch_dir.h"
#include "synthetic_samples.h"

namespace pnlidar::classify::testing {

// Writes `rows` to `name` in `dir` and the sidecar saying `signature`; returns the file's path.
inline std::filesystem::path write_samples_file(const ::pnlidar::testing::ScratchDir& dir, const std::string& name,
                                                const std::string& signature, const Samples& rows) {
  sample_files::SampleTable table;
  table.about = {signature, std::uint32_t(rows.dimension)};
  table.values = rows.values;
  table.labels = rows.labels;
  dir.write(sample_files::sidecar_path(name).string(), sample_files::sidecar_text(table.about));
  return dir.write(name, sample_files::rows_text(table));
}

}  // namespace pnlidar::classify::testing
