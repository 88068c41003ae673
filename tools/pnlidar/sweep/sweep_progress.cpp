#include "sweep_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace pnlidar::sweep {

SweepProgress::SweepProgress(std::string name, std::size_t total, std::size_t done, int workers, bool enabled)
    : name_(std::move(name)), total_(total), done_(done), workers_(std::size_t(std::max(1, workers))),
      enabled_(enabled), tty_(::isatty(STDERR_FILENO)) {}

void SweepProgress::started() { ++running_, draw(); }

void SweepProgress::finished(bool ok, double seconds) {
  running_ = running_ > 0 ? running_ - 1 : 0;
  (ok ? done_ : failed_) += 1;
  seconds_ += seconds, ++timed_;
  draw();
}

void SweepProgress::draw(bool force) {
  if (!enabled_) return;
  const std::string line =
      fmt::format("sweep {}: {}/{} done, {} running, {} failed{}", name_, done_, total_, running_, failed_, eta());
  if (line == last_ && !force) return;
  last_ = line;
  std::fprintf(stderr, tty_ ? "\r%s\033[K" : "%s\n", line.c_str());
}

void SweepProgress::end() {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

std::string SweepProgress::eta() const {
  const std::size_t left = total_ - std::min(total_, done_ + failed_);
  if (timed_ == 0 || left == 0) return "";
  const int s = int(double(left) * seconds_ / double(timed_) / double(std::min<std::size_t>(workers_, left)));
  return s >= 60 ? fmt::format(", ETA {}m{:02}s", s / 60, s % 60) : fmt::format(", ETA {}s", s);
}

}  // namespace pnlidar::sweep
