#include "progress.h"

#include <cstdio>
#include <string>

namespace pnlidar::cli {

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(std::uint64_t frames, std::uint64_t expected) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  bool last = expected > 0 && frames >= expected;
  if (!last && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double fps = elapsed > 0 ? double(frames) / elapsed : 0.0;
  if (expected > 0) {
    constexpr int kWidth = 30;
    double frac = std::min(1.0, double(frames) / double(expected));
    int filled = int(frac * kWidth);
    std::string bar(std::size_t(filled), '#');
    bar.resize(kWidth, '.');
    double eta = fps > 0 ? double(expected - std::min(frames, expected)) / fps : 0.0;
    std::fprintf(stderr, "\r[%s] %llu/%llu frames  %.1f frames/s  ETA %.0fs   ", bar.c_str(),
                 (unsigned long long)frames, (unsigned long long)expected, fps, eta);
  } else {
    std::fprintf(stderr, "\r%llu frames  %.1f frames/s  %.0fs   ", (unsigned long long)frames, fps, elapsed);
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace pnlidar::cli
