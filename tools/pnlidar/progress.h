#pragma once

#include <chrono>
#include <cstdint>

namespace pnlidar::cli {

// A one-line progress bar on stderr: frames, frames/s and ETA. Redrawn at most 10 times
// a second; only used when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  void update(std::uint64_t frames, std::uint64_t expected);
  void finish();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace pnlidar::cli
