#include "segmentation_score.h"

#include <algorithm>
#include <unordered_map>

namespace pnlidar::eval {

void SegmentationCounts::add(HumanOutcome o) {
  ++humans;
  switch (o) {
    case HumanOutcome::Correct: ++correct; break;
    case HumanOutcome::Missed: ++missed; break;
    case HumanOutcome::OverSegmented: ++over; break;
    case HumanOutcome::UnderSegmented: ++under; break;
  }
}

std::size_t SegmentationScore::band_of(double range_m) {
  std::size_t i = 0;
  while (i < kBandEdges.size() && range_m >= kBandEdges[i]) ++i;
  return i;
}

std::vector<HumanOutcome> SegmentationScore::add_frame(std::span<const std::int32_t> point_instance,
                                                       std::span<const std::int32_t> cluster_of_point,
                                                       std::span<const std::uint32_t> cluster_sizes,
                                                       std::span<const HumanToScore> humans) {
  std::unordered_map<std::int32_t, std::uint32_t> slot;
  for (std::size_t h = 0; h < humans.size(); ++h) slot.emplace(humans[h].id, std::uint32_t(h));

  // Every clustered point of a scored person as one (person, cluster) pair; sorting groups
  // them so each person's share of each cluster is one run.
  pairs_.clear();
  const std::size_t n = std::min(point_instance.size(), cluster_of_point.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (point_instance[i] == 0 || cluster_of_point[i] < 0) continue;
    auto it = slot.find(point_instance[i]);
    if (it == slot.end()) continue;
    pairs_.push_back((std::uint64_t(it->second) << 32) | std::uint32_t(cluster_of_point[i]));
  }
  std::sort(pairs_.begin(), pairs_.end());

  std::vector<HumanOutcome> outcomes(humans.size(), HumanOutcome::Missed);
  majority_.assign(humans.size(), -1);
  std::size_t k = 0;
  while (k < pairs_.size()) {
    const std::uint32_t h = std::uint32_t(pairs_[k] >> 32);
    const double labelled = std::max<double>(1.0, humans[h].labelled);
    std::uint32_t holding = 0;  // clusters with at least over_fraction of the person
    std::uint32_t best_cluster = 0, best_count = 0;
    while (k < pairs_.size() && std::uint32_t(pairs_[k] >> 32) == h) {
      const std::uint32_t c = std::uint32_t(pairs_[k]);
      std::uint32_t count = 0;
      while (k < pairs_.size() && pairs_[k] == ((std::uint64_t(h) << 32) | c)) ++count, ++k;
      if (double(count) >= rules_.over_fraction * labelled) ++holding;
      if (count > best_count) best_count = count, best_cluster = c;
    }
    majority_[h] = std::int32_t(best_cluster);
    if (holding >= 2) outcomes[h] = HumanOutcome::OverSegmented;
    else if (double(cluster_sizes[best_cluster]) > rules_.under_ratio * labelled) outcomes[h] = HumanOutcome::UnderSegmented;
    else outcomes[h] = HumanOutcome::Correct;
  }
  for (std::size_t h = 0; h < humans.size(); ++h) {
    total_.add(outcomes[h]);
    bands_[band_of(humans[h].range_m)].add(outcomes[h]);
  }
  return outcomes;
}

}  // namespace pnlidar::eval
