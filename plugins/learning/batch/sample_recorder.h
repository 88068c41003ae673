#pragma once

// learning.batch's files in <output>/samples/: <stage>.libsvm (every sample), its sidecar
// <stage>.libsvm.json, <stage>.origins.csv (where each sample came from, line for line) and
// <stage>_rounds.json (the rounds given out). The two append-only files get each frame's lines in
// one flushed write each; whole files are written atomically. A resumed run reads them back.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include "pnlidar/learning/sample_files.h"

namespace pnlidar::plugins {

// One round given out: its number, the frame it was given at, and its set.
struct GivenRound {
  std::uint64_t round = 0;
  std::uint64_t sequence = 0;  // the frame's header.sequence
  std::uint64_t positives = 0, negatives = 0, rows = 0;
  // Samples of each class in the pool when it was given out (round_pick: spread); absent in
  // records of runs before they were written.
  std::optional<std::uint64_t> arrived_positives, arrived_negatives;

  nlohmann::json to_json() const;
};
nlohmann::json to_json(const std::vector<GivenRound>& rounds);

// What an earlier run in the same folder left.
struct RecordedRun {
  bool found = false;  // there was a sample file to read back
  sample_files::Recorded recorded;
  std::vector<GivenRound> rounds;
};

class SampleRecorder {
 public:
  // A fresh run: empties the sample, origins and rounds files and removes a stale sidecar.
  void start(const std::filesystem::path& dir, const std::string& stage);
  // A resumed run: reads back what the earlier run recorded, rewrites the files from what was kept
  // when a write had been cut short, then appends after it. Starts afresh when there is no sample
  // file. Errors name the file (and line).
  RecordedRun resume(const std::filesystem::path& dir, const std::string& stage);

  bool active() const { return samples_.is_open(); }
  const std::filesystem::path& samples_path() const { return samples_path_; }
  const std::filesystem::path& rounds_path() const { return rounds_path_; }

  void write_sidecar(const sample_files::Sidecar& about) const;
  // Appends one frame's rows and their origins (lines of the two files, in the same order).
  void append(std::string_view rows, std::string_view origins);
  void write_rounds(const std::vector<GivenRound>& rounds) const;
  void close();

 private:
  void name_files(const std::filesystem::path& dir, const std::string& stage);
  void open_streams(std::ios::openmode mode);

  std::filesystem::path samples_path_, origins_path_, rounds_path_;
  std::ofstream samples_, origins_;
};

}  // namespace pnlidar::plugins
