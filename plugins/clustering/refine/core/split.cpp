// Step 1 and 2 of the refinement, on the top-down grid of one cluster: ground residue, the
// height-map watershed, the body cut, and giving small parts back to their neighbours.

#include <algorithm>
#include <cmath>
#include <limits>

#include "pnlidar/clustering/cluster_refiner.h"
#include "sortable.h"

namespace pnlidar::refine {

namespace {
constexpr std::int32_t kUnlabelled = -1;
}  // namespace

std::int32_t ClusterRefiner::find(std::int32_t c) {
  while (parent_[std::size_t(c)] != c) {
    parent_[std::size_t(c)] = parent_[std::size_t(parent_[std::size_t(c)])];
    c = parent_[std::size_t(c)];
  }
  return c;
}

// Cells with no point at least residue_height above the cluster's lowest point within
// residue_radius (whole cells): what is left of the floor around a person's feet, or under
// a car.
std::size_t ClusterRefiner::mark_residue() {
  const BevGrid& g = grid_;
  const float threshold = g.min_z() + config_.residue_height;
  std::size_t high_points = 0;
  for (std::uint32_t cell : g.occupied_cells())
    if (g.zmax(cell) >= threshold) high_points += g.count(cell);
  // A cluster that is all low (a mat, a kerb) is an object, not residue of one.
  if (high_points < config_.min_part_points) return 0;
  const int reach = int(config_.residue_radius / g.cell());
  auto high_near = [&](std::uint32_t cell) {
    if (reach == 0) return false;  // the cell itself is low: that is why it is asked
    if (reach == 1) {
      for (const std::uint32_t n : g.adjacent(cell))
        if (g.zmax(n) >= threshold) return true;
      return g.zmax(cell) >= threshold;
    }
    for (int dr = -reach; dr <= reach; ++dr)
      for (int dc = -reach; dc <= reach; ++dc) {
        const std::int32_t n = g.neighbour(cell, dc, dr);
        if (n != BevGrid::kNone && g.zmax(std::size_t(n)) >= threshold) return true;
      }
    return false;
  };
  bool any = false;
  for (std::uint32_t cell : g.occupied_cells())
    if (g.zmax(cell) < threshold && !high_near(cell)) residue_[cell] = 1, any = true;
  return any ? keep_wide_residue() : 0;
}

// Floor spreads: a patch of low cells narrower than residue_min_width (a foot in mid-stride,
// the lowest ring of a person far away whose feet the ground filter took) is part of the
// body, not floor. Returns the points left as residue.
std::size_t ClusterRefiner::keep_wide_residue() {
  const BevGrid& g = grid_;
  label_.assign(g.cells(), -1);
  std::int32_t patches = 0;
  label_components(true, patches);
  std::size_t residue_points = 0;
  for (std::int32_t patch = 0; patch < patches; ++patch) {
    const auto cells = std::span<const std::uint32_t>(component_cells_)
                           .subspan(component_begin_[std::size_t(patch)],
                                    component_begin_[std::size_t(patch) + 1] - component_begin_[std::size_t(patch)]);
    int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}, hi[2] = {-1, -1};
    for (std::uint32_t cell : cells) {
      lo[0] = std::min(lo[0], g.column(cell)), lo[1] = std::min(lo[1], g.row(cell));
      hi[0] = std::max(hi[0], g.column(cell)), hi[1] = std::max(hi[1], g.row(cell));
    }
    const float width = g.cell() * cells_diagonal(hi[0] - lo[0] + 1, hi[1] - lo[1] + 1);
    for (std::uint32_t cell : cells) {
      if (width < config_.residue_min_width) residue_[cell] = 0, label_[cell] = -1;
      else residue_points += g.count(cell);
    }
  }
  residue_labels_ = patches;  // the wide patches keep their labels; narrow ones' stay unused
  return residue_points;
}

// The cells of each label in [first, end), ascending, as one list: label l's cells are
// bucket_cells_[bucket_begin_[l - first], bucket_begin_[l - first + 1]). Steps that visit one
// label at a time read its bucket instead of scanning every cell again.
void ClusterRefiner::bucket_cells(std::int32_t first, std::int32_t end) {
  const std::size_t n = std::size_t(end - first);
  bucket_begin_.assign(n + 1, 0);
  for (std::uint32_t cell : grid_.occupied_cells())
    if (label_[cell] >= first && label_[cell] < end) ++bucket_begin_[std::size_t(label_[cell] - first) + 1];
  for (std::size_t l = 0; l < n; ++l) bucket_begin_[l + 1] += bucket_begin_[l];
  bucket_cells_.resize(bucket_begin_[n]);
  bucket_fill_.assign(bucket_begin_.begin(), bucket_begin_.end() - 1);
  for (std::uint32_t cell : grid_.occupied_cells())
    if (label_[cell] >= first && label_[cell] < end) bucket_cells_[bucket_fill_[std::size_t(label_[cell] - first)]++] = cell;
}

std::span<const std::uint32_t> ClusterRefiner::bucket(std::int32_t first, std::int32_t label) const {
  const std::size_t l = std::size_t(label - first);
  return {bucket_cells_.data() + bucket_begin_[l], bucket_begin_[l + 1] - bucket_begin_[l]};
}

// Connected components (8-neighbour) of the unlabelled occupied cells that are residue
// (residue_cells) or body (!residue_cells); each gets the next label. The cells of each new
// component are listed too, in the order they were reached: component_cells_ from
// component_begin_[k] to component_begin_[k + 1] for the k-th.
void ClusterRefiner::label_components(bool residue_cells, std::int32_t& next_label) {
  const BevGrid& g = grid_;
  component_cells_.clear();
  component_begin_.assign(1, 0);
  for (std::uint32_t seed : g.occupied_cells()) {
    if (label_[seed] != kUnlabelled || bool(residue_[seed]) != residue_cells) continue;
    const std::int32_t label = next_label++;
    label_[seed] = label;
    component_cells_.push_back(seed);
    // The list is its own stack: cells behind `next` are yet to be expanded.
    for (std::size_t next = component_cells_.size() - 1; next < component_cells_.size(); ++next) {
      for (const std::uint32_t n : g.adjacent(component_cells_[next])) {
        // Residue cells all carry a patch label by the time the body is labelled, so the
        // body's pass needs only the label.
        if (label_[n] != kUnlabelled || (residue_cells && !residue_[n])) continue;
        label_[n] = label;
        component_cells_.push_back(n);
      }
    }
    component_begin_.push_back(std::uint32_t(component_cells_.size()));
  }
}

// Persistence watershed of the max-height map over the cells of one component: cells from
// the highest down join the part of the neighbour nearest to their own height (the surface
// they continue); where two parts meet, the one with the lower peak is absorbed unless its
// peak rises at least min_prominence above this saddle. Neighbours across a cliff (a
// trolley's top beside a person's shoulders) are not joined. Empty cells are bottomless, so
// parts with a gap between them never meet. Each surviving part gets the next label.
void ClusterRefiner::watershed_component(std::span<const std::uint32_t> cells, std::int32_t& next_label) {
  const BevGrid& g = grid_;
  auto higher = [&](std::uint32_t a, std::uint32_t b) { return g.zmax(a) > g.zmax(b) || (g.zmax(a) == g.zmax(b) && a < b); };
  // Highest first, ties by cell id: sorted as one integer key per cell, not through heights.
  height_keys_.resize(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    height_keys_[k] = (std::uint64_t(~ordered_bits(g.zmax(cells[k]))) << 32) | cells[k];
  std::sort(height_keys_.begin(), height_keys_.end());
  sorted_cells_.resize(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) sorted_cells_[k] = std::uint32_t(height_keys_[k]);
  auto linked = [&](std::size_t a, std::size_t b) { return std::abs(g.zmax(a) - g.zmax(b)) <= config_.max_step; };
  for (std::uint32_t cell : sorted_cells_) {
    // The neighbours already flooded and on the same surface, gathered once for both uses.
    std::uint32_t touching[8];
    int touches = 0;
    for (const std::uint32_t n : g.adjacent(cell)) {
      touching[touches] = n;
      touches += parent_[n] >= 0 && linked(n, cell);
    }
    if (touches == 0) {
      parent_[cell] = std::int32_t(cell);  // a new peak: the root of its part is its peak
      continue;
    }
    std::uint32_t best = touching[0];  // the nearest in height: the lowest of them, ties by id
    for (int t = 1; t < touches; ++t) {
      const std::uint32_t n = touching[t];
      if (g.zmax(n) < g.zmax(best) || (g.zmax(n) == g.zmax(best) && n < best)) best = n;
    }
    parent_[cell] = find(std::int32_t(best));
    for (int t = 0; t < touches; ++t) {
      const std::int32_t a = find(std::int32_t(touching[t])), b = find(std::int32_t(cell));
      if (a == b) continue;
      const bool a_higher = higher(std::uint32_t(a), std::uint32_t(b));
      const std::int32_t low = a_higher ? b : a, high = a_higher ? a : b;
      if (g.zmax(std::size_t(low)) - g.zmax(cell) < config_.min_prominence) parent_[std::size_t(low)] = high;
    }
  }
  for (std::uint32_t cell : sorted_cells_) {  // highest first: a root is met before its cells
    const std::int32_t root = find(std::int32_t(cell));
    if (std::uint32_t(root) == cell) {
      label_[cell] = next_label++;
      peak_of_label_.push_back(cell);
    } else {
      label_[cell] = label_[std::size_t(root)];
    }
  }
}

// The footprint width of each group of cells (group k: cells[begin[k], begin[k + 1])), into
// widths_: the extent along the principal axis of the cells' centres weighted by their
// points, plus one cell. Cells, not points: a few times fewer, and 8 cm is finer than any
// width compared here. The moments are sums of integers, exact in any order. Widths are only
// compared with split_min_width, and a narrow group gets an upper bound instead.
void ClusterRefiner::footprint_widths(std::span<const std::uint32_t> cells, std::span<const std::uint32_t> begin) {
  const BevGrid& g = grid_;
  const std::size_t n = begin.size() - 1;
  widths_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Moments m;
    const auto group = cells.subspan(begin[k], begin[k + 1] - begin[k]);
    int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}, hi[2] = {-1, -1};
    for (std::uint32_t cell : group) {
      m.add(g.column(cell), g.row(cell), double(g.count(cell)));
      lo[0] = std::min(lo[0], g.column(cell)), lo[1] = std::min(lo[1], g.row(cell));
      hi[0] = std::max(hi[0], g.column(cell)), hi[1] = std::max(hi[1], g.row(cell));
    }
    // No extent exceeds the diagonal of the cells' box, and widths are only compared with
    // split_min_width: a group whose diagonal is not above it needs no axis.
    const float bound = g.cell() * (cells_diagonal(hi[0] - lo[0], hi[1] - lo[1]) * 1.00001f + 1.0f);  // rounding
    if (bound <= config_.split_min_width) {
      widths_[k] = bound;
      continue;
    }
    m.solve_axis();
    for (std::uint32_t cell : group) m.project(g.column(cell), g.row(cell));
    widths_[k] = g.cell() * (m.extent() + 1.0f);
  }
}

// A part that is still wider than a person, under a head-like peak, keeps the cells within
// body_radius of the peak; the rest becomes parts of its own.
bool ClusterRefiner::cut_to_head(std::int32_t label, std::int32_t& next_label) {
  const BevGrid& g = grid_;
  const std::uint32_t peak = peak_of_label_[std::size_t(label - peak_first_label_)];
  const float peak_z = g.zmax(peak), height = peak_z - g.min_z();
  if (height < config_.head_min_height || height > config_.head_max_height) return false;
  const auto cells = bucket(peak_first_label_, label);
  double around = 0;
  std::size_t n = 0;
  for (std::uint32_t cell : cells) {
    const float d = g.distance(cell, peak);
    if (d >= 0.5f * config_.body_radius && d <= config_.body_radius) around += g.zmax(cell), ++n;
  }
  if (n == 0 || around / double(n) > double(peak_z - config_.head_drop)) return false;
  std::size_t cut = 0;
  for (std::uint32_t cell : cells)
    if (g.distance(cell, peak) > config_.body_radius) label_[cell] = kUnlabelled, ++cut;
  // The cut cells are unlabelled body cells now: their components are the new parts.
  if (cut > 0) label_components(false, next_label);
  return cut > 0;
}

void ClusterRefiner::cut_wide_parts(std::int32_t& next_label) {
  const std::int32_t end = next_label;
  bucket_cells(peak_first_label_, end);
  footprint_widths(bucket_cells_, bucket_begin_);
  for (std::int32_t label = peak_first_label_; label < end; ++label)
    if (widths_[std::size_t(label - peak_first_label_)] > config_.split_min_width && cut_to_head(label, next_label))
      ++stats_.body_cuts;
}

// Parts of fewer than min_part_points points (an arm, a foot, a stray return) join the part
// they touch most; a small part that touches none stays as it is. One pass over the cells
// counts every contact of a small part with a large one.
void ClusterRefiner::absorb_small_parts(std::int32_t first_label, std::int32_t end_label) {
  const BevGrid& g = grid_;
  part_size_.assign(std::size_t(end_label - first_label), 0);
  for (std::uint32_t cell : g.occupied_cells())
    if (label_[cell] >= first_label) part_size_[std::size_t(label_[cell] - first_label)] += std::uint32_t(g.count(cell));
  auto small = [&](std::int32_t l) { return l >= first_label && part_size_[std::size_t(l - first_label)] < config_.min_part_points; };
  contacts_.clear();  // (small label - first) << 32 | (large label - first), one per touching cell pair
  for (std::uint32_t cell : g.occupied_cells()) {
    if (!small(label_[cell])) continue;
    for (const std::uint32_t n : g.adjacent(cell)) {
      const std::int32_t other = label_[n];
      if (other >= first_label && !small(other))
        contacts_.push_back((std::uint64_t(label_[cell] - first_label) << 32) | std::uint64_t(other - first_label));
    }
  }
  if (contacts_.empty()) return;
  std::sort(contacts_.begin(), contacts_.end());
  into_.resize(part_size_.size());
  for (std::size_t l = 0; l < into_.size(); ++l) into_[l] = std::int32_t(l);
  for (std::size_t k = 0; k < contacts_.size();) {  // per small part: the large part with most contacts
    const std::uint64_t part = contacts_[k] >> 32;
    std::uint64_t best = 0, best_count = 0;
    while (k < contacts_.size() && contacts_[k] >> 32 == part) {
      const std::uint64_t pair = contacts_[k];
      std::uint64_t count = 0;
      while (k < contacts_.size() && contacts_[k] == pair) ++count, ++k;
      if (count > best_count) best_count = count, best = pair & 0xffffffffu;
    }
    into_[part] = std::int32_t(best);
  }
  for (std::uint32_t cell : g.occupied_cells())
    if (label_[cell] >= first_label) label_[cell] = first_label + into_[std::size_t(label_[cell] - first_label)];
}

}  // namespace pnlidar::refine
