#include "pnlidar/sequence_range.h"

#include <algorithm>

#include <fmt/format.h>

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

}  // namespace pnlidar
