#pragma once

#include <filesystem>
#include <utility>
#include <vector>

#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

class BevScenesSource : public Stage {
 public:
  static void declare(Contract& c);
  static void validate(const Params& p, std::vector<ParamIssue>& issues);
  void open(StageContext& ctx, const Params& p) override;
  void process(FrameContext& f) override;

 private:
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> files_;
  std::size_t next_ = 0;
};

}  // namespace pnlidar::plugins
