#pragma once

// The sweep's progress line on stderr: cells done, running and failed, and the time left from
// the cells finished so far. Redrawn in place on a terminal, a line per change otherwise.

#include <cstddef>
#include <string>

namespace pnlidar::sweep {

class SweepProgress {
 public:
  SweepProgress(std::string name, std::size_t total, std::size_t done, int workers, bool enabled);
  void started();
  void finished(bool ok, double seconds);
  void draw(bool force = false);
  void end();

 private:
  std::string eta() const;
  std::string name_, last_;
  std::size_t total_, done_, failed_ = 0, running_ = 0, timed_ = 0;
  double seconds_ = 0;
  std::size_t workers_;
  bool enabled_, tty_;
};

}  // namespace pnlidar::sweep
