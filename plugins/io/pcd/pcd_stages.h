#pragma once

// sources.pcd and sinks.pcd: the stage adapters around the PCD / L-CAS core in core/.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "pnlidar/stage.h"

namespace pnlidar::plugins {

class PcdSource : public Stage {
 public:
  static void declare(Contract& c);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;
  void close(StageContext& ctx) override;
  void reset() override;

 private:
  enum class Labels { Auto, Required, None };
  struct FrameFile {
    std::filesystem::path path;
    std::uint64_t sequence = 0;
    double stamp = 0;
  };
  void plan_passes();

  std::vector<FrameFile> files_;  // the frames from `first`, `frames` of them
  std::filesystem::path label_dir_;
  Labels labels_ = Labels::Auto;
  bool loop_ = false;
  std::string sensor_;
  std::size_t next_ = 0;
  // Each loop pass shifts sequence numbers and stamps on, so they keep increasing.
  std::uint64_t pass_ = 0, sequence_step_ = 0;
  double stamp_step_ = 0;
  std::uint64_t dropped_points_ = 0, files_with_drops_ = 0;
};

class PcdSink : public Stage {
 public:
  static void declare(Contract& c);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;

 private:
  std::filesystem::path dir_;  // empty: the run writes no files
  bool by_stamp_ = false;
  std::set<std::string> written_;
};

}  // namespace pnlidar::plugins
