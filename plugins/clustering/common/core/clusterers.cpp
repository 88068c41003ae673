#include "pnlidar/clustering/clusterers.h"

#include <cmath>
#include <numeric>

namespace pnlidar::clustering {

double border_band(const RingLayout& rings, std::size_t a) {
  return std::sqrt(double(squared_threshold(rings.tolerance(a)))) * (1.0 + 1e-4) + 1e-9;
}

void ComponentAssembler::assemble(const std::vector<std::uint32_t>& component, std::size_t id_bound,
                                  const SizeLimits& limits, Clusters& out) {
  constexpr std::uint32_t kRejected = kNone - 1;
  count_.assign(id_bound, 0);
  for (std::uint32_t c : component)
    if (c != kNone) ++count_[c];
  id_.assign(id_bound, kNone);
  out.clear();
  std::uint32_t clusters = 0, total = 0;
  for (std::uint32_t c : component) {
    if (c == kNone || id_[c] != kNone) continue;
    if (limits.accepts(count_[c])) {
      id_[c] = clusters++;
      total += count_[c];
      out.offsets.push_back(total);
    } else {
      id_[c] = kRejected;
    }
  }
  out.indices.resize(total);
  cursor_.assign(out.offsets.begin(), out.offsets.end() - 1);
  for (std::size_t i = 0; i < component.size(); ++i) {
    const std::uint32_t c = component[i];
    if (c == kNone) continue;
    const std::uint32_t k = id_[c];
    if (k < clusters) out.indices[cursor_[k]++] = std::uint32_t(i);
  }
}

void FastEuclidean::cluster(const CloudView& cloud, double tolerance, const SizeLimits& limits, Clusters& out) {
  grid_.run(cloud, tolerance);
  component_.resize(cloud.size);
  for (std::size_t i = 0; i < cloud.size; ++i) component_[i] = grid_.component(i);
  assembler_.assemble(component_, grid_.id_bound(), limits, out);
}

void FastAdaptive::cluster(const CloudView& cloud, const AdaptiveConfig& config, Clusters& out) {
  const RingLayout& layout = config.rings;
  rings_.assign(cloud, layout, config.range_mode);
  gid_.assign(cloud.size, ComponentAssembler::kNone);
  gparent_.clear();
  for (std::size_t k = 0; k < layout.size(); ++k) {
    const auto items = rings_.ring(k);
    if (items.empty()) continue;
    grid_.run(cloud, items, layout.tolerance(k));
    const auto base = std::uint32_t(gparent_.size());
    gparent_.resize(base + grid_.id_bound());
    std::iota(gparent_.begin() + base, gparent_.end(), base);
    for (std::size_t j = 0; j < items.size(); ++j) gid_[items[j]] = base + grid_.component(j);
  }
  if (config.merge_ring_borders) merge_borders(cloud, config);
  for (auto& g : gid_)
    if (g != ComponentAssembler::kNone) g = gfind(g);
  assembler_.assemble(gid_, gparent_.size(), config.limits, out);
}

void FastAdaptive::merge_borders(const CloudView& cloud, const AdaptiveConfig& config) {
  const RingLayout& layout = config.rings;
  for (std::size_t a = 0; a + 1 < layout.size(); ++a) {
    const auto inner = rings_.ring(a);
    if (inner.empty()) continue;
    const double ra = layout.outer_radius(a), band = border_band(layout, a);
    const double lo = ra - band, lo2 = lo > 0 ? lo * lo : 0.0, hi2 = (ra + band) * (ra + band);
    band_.clear();
    for (std::uint32_t p : inner)
      if (rings_.r2[p] > lo2) band_.push_back(p);
    const std::size_t inner_count = band_.size();
    if (inner_count == 0) continue;
    for (std::size_t k = a + 1; k < layout.size() && layout.inner_radius(k) < ra + band; ++k)
      for (std::uint32_t p : rings_.ring(k))
        if (rings_.r2[p] <= hi2) band_.push_back(p);
    if (band_.size() == inner_count) continue;
    // Edges among these points closer than ring a's tolerance: the new ones are exactly the
    // cross-border pairs (pairs within one ring, or across a farther border, already exist
    // with a tolerance at least as large).
    grid_.run(cloud, band_, layout.tolerance(a));
    rep_.assign(grid_.id_bound(), ComponentAssembler::kNone);
    for (std::size_t j = 0; j < band_.size(); ++j) {
      const std::uint32_t c = grid_.component(j), g = gid_[band_[j]];
      if (rep_[c] == ComponentAssembler::kNone) rep_[c] = g;
      else gunite(rep_[c], g);
    }
  }
}

}  // namespace pnlidar::clustering
