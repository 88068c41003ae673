#pragma once

// The model files of a classifier stage: <output>/models/<stage>/round_<k>.json for every model
// and latest.json for the newest, each written through a temporary file and a rename; reading one
// back (the `model` parameter, or latest.json when a run resumes); and clearing what an earlier
// run left, when a run starts afresh in the same folder.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "pnlidar/classifiers/classifier_stage.h"
#include "pnlidar/log.h"

namespace pnlidar::classifiers {

// A model file of `backend`'s family: format, family and arrays checked (classify::read_model_file).
// Throws std::runtime_error naming the file.
std::shared_ptr<ScaledModel> load_model_file(const ClassifierBackend& backend, const std::filesystem::path& file);

class ModelSaver {
 public:
  // Models go to `dir`; empty: they are not written.
  void open(std::filesystem::path dir, Logger log) {
    dir_ = std::move(dir);
    log_ = std::move(log);
  }

  bool enabled() const { return !dir_.empty(); }
  std::filesystem::path latest_path() const { return dir_ / "latest.json"; }
  // round_<k>.json, then latest.json unless a model of a later submission (`order`) already wrote
  // it. Thread-safe. Returns an error message, empty on success: a model that cannot be written is
  // still used.
  std::string save(const ScaledModel& model, std::uint64_t order);
  // A model's file text, made once (in the training task, off the frame thread) for both files.
  static std::string file_text(const ScaledModel& model);
  // Only round_<k>.json (a model trained but not yet, or never, used), and only latest.json.
  std::string save_round(std::int64_t round, const std::string& text);
  std::string save_latest(std::int64_t round, const std::string& text, std::uint64_t order);
  // The round_<k>.json files an earlier run left, by round.
  std::vector<std::pair<std::int64_t, std::filesystem::path>> round_files() const;
  // A fresh run: removes the round_<k>.json and latest.json an earlier run left, so that resuming
  // this run never starts from a model of that one.
  void remove_earlier_models() const;

 private:
  std::filesystem::path dir_;  // empty: models are not written
  Logger log_;
  std::mutex mutex_;
  std::uint64_t latest_order_ = 0;
};

}  // namespace pnlidar::classifiers
