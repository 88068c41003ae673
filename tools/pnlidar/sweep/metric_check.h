#pragma once

// Every metric of a sweep must be in some cell. Checked on the first finished cell of each
// base pipeline (the pipelines of one sweep may name their evaluators differently); once each
// has one, a metric found in none is reported, with what that cell has instead.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace pnlidar::sweep {

class MetricCheck {
 public:
  MetricCheck(const std::vector<Metric>& metrics, const std::vector<Cell>& cells);
  // A finished cell of base pipeline `pipeline`, in `dir`. Returns false once a metric is known
  // to be missing (and prints it, with its place in the sweep file).
  bool add(std::size_t pipeline, const std::filesystem::path& dir, const std::string& cell);
  bool ok() const { return ok_; }

 private:
  const std::vector<Metric>& metrics_;
  std::set<std::size_t> waiting_;  // base pipelines without a checked cell yet
  std::vector<bool> found_;
  std::vector<std::string> problem_;
  bool ok_ = true;
};

}  // namespace pnlidar::sweep
