#pragma once

// A range of frames by their header.sequence, as stages take it in a parameter: [first, last],
// both included, last -1 for no end. Evaluators score, learners learn from and sinks draw only
// the frames in it; declaring, checking and reading it here keeps its spelling and its
// messages the same in every stage.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pnlidar/export.h"

namespace pnlidar {

class Contract;
class ParamSpec;
class Params;
struct ParamIssue;

struct SequenceRange {
  std::uint64_t first = 0;
  std::optional<std::uint64_t> last;  // none: no end

  bool contains(std::uint64_t sequence) const { return sequence >= first && (!last || sequence <= *last); }
};

// Declares `name` as an int list [first, last], by default [0, -1] (every frame), or by
// default [] (no range) when `may_be_empty`. Add the doc on the returned spec.
PNLIDAR_API ParamSpec& declare_sequence_range(Contract& c, std::string name, bool may_be_empty = false);

// Adds an issue about `name` unless it is [first, last] with first >= 0 and last -1 or >= first
// (or [], if it was declared `may_be_empty`).
PNLIDAR_API void check_sequence_range(const Params& p, const std::string& name, std::vector<ParamIssue>& issues);

// The range `name` gives; none for [].
PNLIDAR_API std::optional<SequenceRange> sequence_range_of(const Params& p, const std::string& name);

// Frames first, first + stride, ... (count of them).
struct FrameSegment {
  std::uint64_t first = 0, count = 1, stride = 1;
};

// The frames a source will produce, as it announces them in its output description:
// {"segments": [[first, count, stride], ...]} (sources.simulator). A stage that must act at the
// last frame of its range, or know how many frames its range will hold, reads it from here
// rather than waiting for a frame that may never come.
class PNLIDAR_API FramePlan {
 public:
  // The plan `description` announces; none when it announces none. Throws
  // std::invalid_argument naming the segment that is not [first >= 0, count >= 1, stride >= 1].
  static std::optional<FramePlan> announced_in(const nlohmann::json& description);

  explicit FramePlan(std::vector<FrameSegment> segments) : segments_(std::move(segments)) {}

  std::uint64_t frames_in(const SequenceRange& range) const;
  // The last planned frame in `range`; none when no planned frame is in it.
  std::optional<std::uint64_t> last_in(const SequenceRange& range) const;
  const std::vector<FrameSegment>& segments() const { return segments_; }

 private:
  std::vector<FrameSegment> segments_;
};

}  // namespace pnlidar
