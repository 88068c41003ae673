#include "pnlidar/clustering/scan_line_run.h"

#include <stdexcept>

namespace pnlidar::seg {

ScanLineRun::ScanLineRun(RunClusterParams params) : params_(params) {
  if (!(params.run_threshold > 0.0) || !(params.merge_threshold > 0.0))
    throw std::invalid_argument("scan line run: thresholds must be > 0");
  if (params.merge_window < 0) throw std::invalid_argument("scan line run: merge_window must be >= 0");
  run2_ = float(params.run_threshold * params.run_threshold);
  merge2_ = float(params.merge_threshold * params.merge_threshold);
}

void ScanLineRun::label_pixels() {
  const int rows = image_.rows(), cols = image_.cols();
  sets_.reset(0);
  run_.resize(image_.pixels());
  // Both passes go column by column, as the image is stored; each scan line keeps its own
  // state, so the result is that of walking every line in turn.
  // 1. Runs along each scan line, closing each line on itself.
  prev_.assign(std::size_t(rows), -1);
  first_.assign(std::size_t(rows), -1);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const std::size_t p = image_.index(r, c);
      if (image_.point_at(p) < 0) continue;
      const std::int64_t q = prev_[std::size_t(r)];
      if (q >= 0 && dist2(p, std::size_t(q)) < run2_) run_[p] = run_[std::size_t(q)];
      else run_[p] = sets_.add();
      if (first_[std::size_t(r)] < 0) first_[std::size_t(r)] = std::int64_t(p);
      prev_[std::size_t(r)] = std::int64_t(p);
    }
  }
  for (int r = 0; r < rows; ++r) {
    const std::int64_t first = first_[std::size_t(r)], last = prev_[std::size_t(r)];
    if (first >= 0 && last != first && dist2(std::size_t(last), std::size_t(first)) < run2_)
      sets_.unite(run_[std::size_t(last)], run_[std::size_t(first)]);
  }
  // 2. Merging with the scan line below: the nearest point within the window decides, and
  // "the nearest is closer than Th_merge" is "any is", so the same column is tried first and
  // the search stops at the first close enough.
  const int window = params_.merge_window <= (cols - 1) / 2 ? params_.merge_window : (cols - 1) / 2;
  for (int c = 0; c < cols; ++c) {
    for (int r = 1; r < rows; ++r) {
      const std::size_t p = image_.index(r, c);
      if (image_.point_at(p) < 0) continue;
      for (int k = 0; k <= 2 * window; ++k) {
        const int dc = (k + 1) / 2 * (k % 2 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
        int cc = c + dc;
        if (cc < 0) cc += cols;
        else if (cc >= cols) cc -= cols;
        const std::size_t q = image_.index(r - 1, cc);
        if (image_.point_at(q) < 0) continue;
        if (dist2(p, q) < merge2_) {
          sets_.unite(run_[p], run_[q]);
          break;
        }
      }
    }
  }
}

}  // namespace pnlidar::seg
