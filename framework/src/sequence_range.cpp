#include "pnlidar/sequence_range.h"

#include <algorithm>

#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pnlidar/contract.h"
#include "pnlidar/params.h"
#include "pnlidar/stage.h"

namespace pnlidar {

ParamSpec& declare_sequence_range(Contract& c, std::string name, bool may_be_empty) {
  std::vector<std::int64_t> fallback;
  if (!may_be_empty) fallback = {0, -1};
  return c.param(std::move(name), fallback).length(may_be_empty ? 0 : 2, 2).at_least(-1);
}

void check_sequence_range(const Params& p, const std::string& name, std::vector<ParamIssue>& issues) {
  const auto range = p.get<std::vector<std::int64_t>>(name);
  if (range.empty()) return;  // the declaration's length says whether [] is allowed
  if (range.size() != 2) {
    issues.push_back({name, "give [first, last] (last -1: no end), or [] for none"});
    return;
  }
  if (range[0] < 0) issues.push_back({name, fmt::format("the first sequence is {}; it must be >= 0", range[0])});
  if (range[1] >= 0 && range[1] < range[0])
    issues.push_back({name, fmt::format("the last sequence, {}, is before the first, {} (use -1 for no end)", range[1],
                                        range[0])});
}

std::optional<SequenceRange> sequence_range_of(const Params& p, const std::string& name) {
  const auto range = p.get<std::vector<std::int64_t>>(name);
  if (range.size() != 2) return std::nullopt;
  SequenceRange r;
  r.first = std::uint64_t(std::max<std::int64_t>(range[0], 0));
  if (range[1] >= 0) r.last = std::uint64_t(range[1]);
  return r;
}

namespace {

bool integer_at_least(const nlohmann::json& v, std::int64_t min) {
  return v.is_number_integer() && v.get<std::int64_t>() >= min;
}

// The indices i of a segment's frames first + i * stride that lie in `range`: [lo, hi], or
// none.
std::optional<std::pair<std::uint64_t, std::uint64_t>> indices_in(const FrameSegment& s, const SequenceRange& range) {
  const std::uint64_t lo = s.first >= range.first ? 0 : (range.first - s.first + s.stride - 1) / s.stride;
  std::uint64_t hi = s.count - 1;
  if (range.last) {
    if (*range.last < s.first) return std::nullopt;
    hi = std::min(hi, (*range.last - s.first) / s.stride);
  }
  if (lo > hi) return std::nullopt;
  return std::pair{lo, hi};
}

}  // namespace

std::optional<FramePlan> FramePlan::announced_in(const nlohmann::json& description) {
  if (!description.is_object() || !description.contains("segments")) return std::nullopt;
  const nlohmann::json& rows = description["segments"];
  if (!rows.is_array()) throw std::invalid_argument("'segments' is not a list: " + rows.dump());
  std::vector<FrameSegment> segments;
  for (const nlohmann::json& s : rows) {
    if (!s.is_array() || s.size() != 3 || !integer_at_least(s[0], 0) || !integer_at_least(s[1], 1) ||
        !integer_at_least(s[2], 1))
      throw std::invalid_argument("segment " + s.dump() + " is not [first >= 0, count >= 1, stride >= 1]");
    segments.push_back({s[0].get<std::uint64_t>(), s[1].get<std::uint64_t>(), s[2].get<std::uint64_t>()});
  }
  return FramePlan(std::move(segments));
}

std::uint64_t FramePlan::frames_in(const SequenceRange& range) const {
  std::uint64_t n = 0;
  for (const FrameSegment& s : segments_)
    if (const auto i = indices_in(s, range)) n += i->second - i->first + 1;
  return n;
}

std::optional<std::uint64_t> FramePlan::last_in(const SequenceRange& range) const {
  std::optional<std::uint64_t> last;
  for (const FrameSegment& s : segments_)
    if (const auto i = indices_in(s, range)) last = std::max(last.value_or(0), s.first + i->second * s.stride);
  return last;
}

}  // namespace pnlidar
