#pragma once

// sources.kitti and sinks.kitti_labels: the stage adapters around the KITTI core in core/.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pnlidar/io/kitti_calib.h"
#include "pnlidar/stage.h"

namespace pnlidar::plugins {

// "000042": the base name of frame 42's files in every KITTI folder.
inline std::string kitti_frame_stem(std::uint64_t id) {
  std::string s = std::to_string(id);
  return s.size() >= 6 ? s : std::string(6 - s.size(), '0') + s;
}

class KittiSource : public Stage {
 public:
  static void declare(Contract& c);
  static void validate(const Params& p, std::vector<ParamIssue>& issues);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;
  void close(StageContext& ctx) override;
  void reset() override { next_ = 0; }

 private:
  std::filesystem::path root_;
  std::vector<std::uint64_t> frames_;
  std::vector<std::string> classes_;
  bool has_labels_ = false;
  std::size_t next_ = 0;
  std::uint64_t dropped_points_ = 0, files_with_drops_ = 0, frames_without_rings_ = 0;
};

class KittiLabelSink : public Stage {
 public:
  static void declare(Contract& c);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;

 private:
  std::filesystem::path dir_;          // empty: the run writes no files
  std::filesystem::path calib_dir_;    // per-frame calib/NNNNNN.txt files, or
  std::optional<kitti::KittiCalib> calib_;  // one calibration for every frame
  std::string type_ = "Pedestrian";         // detections' KITTI type
  double min_score_ = 0;
};

}  // namespace pnlidar::plugins
