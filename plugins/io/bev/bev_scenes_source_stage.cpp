// sources.bev_scenes: the frames sinks.bev saved (save_scenes), read back one per frame, so that
// `pnlidar view` draws a finished run again without running its pipeline.

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

#include "bev_scene_payload.h"
#include "bev_stages.h"
#include "core/scene_file.h"
#include "pnlidar/sequence_range.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

void BevScenesSource::declare(Contract& c) {
  c.doc("Reads the bird's-eye frames sinks.bev saved (save_scenes: true), in frame order").category(Category::Source);
  c.output<BevScenePayload>("scene", "one saved frame: what was drawn and how");
  c.path("dir").doc("a sinks.bev scenes folder (<output>/<dir>/scenes)");
  declare_sequence_range(c, "sequence_range")
      .doc("[first, last] frames read, inclusive; -1: no end");
}

void BevScenesSource::validate(const Params& p, std::vector<ParamIssue>& issues) {
  check_sequence_range(p, "sequence_range", issues);
}

void BevScenesSource::open(StageContext& ctx, const Params& p) {
  const fs::path dir = p.get<std::string>("dir");
  const SequenceRange range = *sequence_range_of(p, "sequence_range");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ParamError("dir", fmt::format("{}: no such folder", dir.string()));
  files_.clear();
  next_ = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".bev") continue;
    const std::string stem = e.path().stem().string();
    std::uint64_t seq = 0;
    const auto [ptr, err] = std::from_chars(stem.data(), stem.data() + stem.size(), seq);
    if (err != std::errc() || ptr != stem.data() + stem.size()) continue;
    if (!range.contains(seq)) continue;
    files_.emplace_back(seq, e.path());
  }
  std::sort(files_.begin(), files_.end());
  if (files_.empty()) throw ParamError("dir", fmt::format("{}: no saved frame (.bev) in the range asked for", dir.string()));
  ctx.set_expected_frames(files_.size());
}

void BevScenesSource::process(FrameContext& f) {
  if (next_ >= files_.size()) return f.end_of_stream();
  auto& out = f.emplace<BevScenePayload>("scene");
  bev::SavedScene saved = bev::read_scene_file(files_[next_++].second);
  out.scene = std::move(saved.scene);
  out.style = saved.style;
}

}  // namespace pnlidar::plugins
