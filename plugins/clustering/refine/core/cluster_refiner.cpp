#include "pnlidar/clustering/cluster_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pnlidar::refine {

namespace {
// All three coordinates finite: x * 0 is 0 for a finite x and NaN for an infinite or NaN one
// (one compare instead of three classifications).
bool finite(float x, float y, float z) { return x * 0.0f + y * 0.0f + z * 0.0f == 0.0f; }
}  // namespace

// The box, the x, y sums and the count of cluster k's finite points, and the check that each
// index is inside the cloud. Plain locals, so that the loop stays in registers. Nearly every
// cluster is all finite: the first pass does not test each point, since a NaN or an infinity
// shows in the sums; only then does a second pass skip the bad points.
ClusterRefiner::Extent ClusterRefiner::measure(const clustering::CloudView& cloud, std::span<const std::uint32_t> given,
                                               std::size_t k) {
  const float* data = cloud.data;
  const std::size_t stride = cloud.stride, size = cloud.size;
  for (int pass = 0; pass < 2; ++pass) {
    const bool check = pass == 1;
    float x0 = 1e30f, y0 = 1e30f, z0 = 1e30f, x1 = -1e30f, y1 = -1e30f, z1 = -1e30f, sz = 0;
    double sx = 0, sy = 0;
    std::size_t n = 0;
    for (std::uint32_t i : given) {
      if (i >= size)
        throw std::out_of_range("cluster " + std::to_string(k) + " holds point " + std::to_string(i) + " of a cloud of " +
                                std::to_string(size) + " points");
      const float* p = data + std::size_t(i) * stride;
      const float x = p[0], y = p[1], z = p[2];
      if (check && !finite(x, y, z)) continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), z0 = std::min(z0, z);
      x1 = std::max(x1, x), y1 = std::max(y1, y), z1 = std::max(z1, z);
      sx += x, sy += y, sz += z, ++n;
    }
    // A float sum of finite z may overflow to infinity; then the careful pass runs needlessly.
    if (check || finite(float(sx), float(sy), sz)) return Extent{Box{{x0, y0, z0}, {x1, y1, z1}}, sx, sy, n};
  }
  return {};
}

std::string RefineConfig::problem() const {
  auto positive = [](float v) { return std::isfinite(v) && v > 0; };
  if (!positive(residue_height)) return "residue_height: must be > 0";
  if (!(residue_radius >= 0)) return "residue_radius: must be >= 0";
  if (!(residue_min_width >= 0)) return "residue_min_width: must be >= 0";
  if (!positive(cell_size)) return "cell_size: must be > 0";
  if (!(azimuth_resolution_deg >= 0 && azimuth_resolution_deg < 90)) return "azimuth_resolution_deg: must be in [0, 90)";
  if (!positive(split_min_width)) return "split_min_width: must be > 0";
  if (!(min_prominence >= 0)) return "min_prominence: must be >= 0";
  if (!positive(max_step)) return "max_step: must be > 0";
  if (!(head_min_height < head_max_height)) return "head_max_height: must be above head_min_height";
  if (!positive(body_radius)) return "body_radius: must be > 0";
  if (body_radius < cell_size) return "body_radius: must be at least cell_size";
  if (!(join_gap >= 0)) return "join_gap: must be >= 0";
  if (!(join_min_vertical_gap >= 0)) return "join_min_vertical_gap: must be >= 0";
  if (!positive(join_max_width)) return "join_max_width: must be > 0";
  if (!positive(join_max_height)) return "join_max_height: must be > 0";
  if (split && join && join_max_width > split_min_width)
    return "join_max_width: must not exceed split_min_width, or a joined cluster would be split again";
  return {};
}

void RefineStats::add(const RefineStats& o) {
  clusters_in += o.clusters_in, clusters_out += o.clusters_out, non_finite_points += o.non_finite_points;
  residue_points += o.residue_points, split_clusters += o.split_clusters, body_cuts += o.body_cuts, joins += o.joins;
}

ClusterRefiner::ClusterRefiner(RefineConfig config) : config_(config) {
  if (const std::string p = config_.problem(); !p.empty()) throw std::invalid_argument(p);
  ring_slope_ = float(std::tan(config_.vertical_resolution_deg * std::numbers::pi / 180.0));
}

void ClusterRefiner::refine(const clustering::CloudView& cloud, std::span<const std::uint32_t> indices,
                            std::span<const std::uint32_t> offsets, clustering::Clusters& out) {
  stats_ = {};
  const std::size_t clusters = offsets.empty() ? 0 : offsets.size() - 1;
  stats_.clusters_in = clusters;
  part_points_.clear();
  parts_.clear();
  for (std::size_t k = 0; k < clusters; ++k) {
    if (offsets[k] > offsets[k + 1] || offsets[k + 1] > indices.size())
      throw std::out_of_range("cluster " + std::to_string(k) + "'s offsets [" + std::to_string(offsets[k]) + ", " +
                              std::to_string(offsets[k + 1]) + ") leave the list of " + std::to_string(indices.size()) +
                              " indices");
    const auto given = indices.subspan(offsets[k], offsets[k + 1] - offsets[k]);
    std::span<const std::uint32_t> members = given;
    const Extent extent = measure(cloud, given, k);
    const bool all_finite = extent.finite == given.size();
    if (!all_finite) {
      finite_.clear();
      for (std::uint32_t i : given)
        if (finite(cloud.x(i), cloud.y(i), cloud.z(i))) finite_.push_back(i);
      stats_.non_finite_points += given.size() - finite_.size();
      members = finite_;
    }
    if (members.empty()) continue;
    const std::size_t before = parts_.size();
    split_cluster(cloud, members, extent);
    std::size_t objects = 0;
    for (std::size_t p = before; p < parts_.size(); ++p) objects += parts_[p].residue ? 0 : 1;
    if (objects > 1) ++stats_.split_clusters;
  }
  if (config_.join) join_parts();
  write_output(out);
  stats_.clusters_out = out.size();
}

void ClusterRefiner::split_cluster(const clustering::CloudView& cloud, std::span<const std::uint32_t> members,
                                   const Extent& extent) {
  const Box& box = extent.box;
  // Flat (a ring of floor, a mat): no residue above a body, no peak above a saddle.
  if (box.hi[2] - box.lo[2] < std::max(config_.residue_height, config_.min_prominence)) {
    emit_whole(members, box);
    return;
  }
  const double range = std::hypot(extent.sx, extent.sy) / double(members.size());
  const double azimuth = config_.azimuth_resolution_deg * std::numbers::pi / 180.0;
  grid_.build(cloud, members, std::max(config_.cell_size, float(2.0 * range * azimuth)), box);
  residue_.assign(grid_.cells(), 0);
  residue_labels_ = 0;
  const std::size_t residue = config_.ground_residue != ResidueMode::kOff ? mark_residue() : 0;
  stats_.residue_points += residue;
  // The box of the body's cells bounds its footprint: most clusters are too small to look further.
  const bool wide = config_.split && body_box_diagonal() > config_.split_min_width;
  if (!wide && (residue == 0 || config_.ground_residue == ResidueMode::kDrop)) {
    if (residue > 0) emit_body(cloud, members);
    else emit_whole(members, box);
    return;
  }
  if (residue == 0) label_.assign(grid_.cells(), -1);  // else it holds the residue patches' labels
  std::int32_t next_label = residue > 0 ? residue_labels_ : 0;
  const std::int32_t body_label = next_label;
  if (wide) {
    split_body(next_label);
  } else {
    for (std::uint32_t cell : grid_.occupied_cells())
      if (!residue_[cell]) label_[cell] = body_label;
    ++next_label;
  }
  if (residue == 0 && one_label()) emit_whole(members, box);  // nothing was cut
  else emit_parts(cloud, members, body_label, next_label);
}

// The body (all but the residue) in its 8-connected components; components wider than a
// person go through the watershed, and its parts still that wide through the body cut.
void ClusterRefiner::split_body(std::int32_t& next_label) {
  const std::int32_t body_label = next_label;
  label_components(false, next_label);
  const std::int32_t components_end = next_label;
  footprint_widths(component_cells_, component_begin_);
  component_widths_.assign(widths_.begin(), widths_.end());  // widths_ is reused below
  // The component lists are refilled by the body cut's own labelling below: keep them.
  watershed_cells_.assign(component_cells_.begin(), component_cells_.end());
  watershed_begin_.assign(component_begin_.begin(), component_begin_.end());
  parent_.assign(grid_.cells(), -1);
  peak_of_label_.clear();
  peak_first_label_ = next_label;
  for (std::int32_t c = body_label; c < components_end; ++c) {
    const std::size_t k = std::size_t(c - body_label);
    if (component_widths_[k] > config_.split_min_width)
      watershed_component({watershed_cells_.data() + watershed_begin_[k], watershed_begin_[k + 1] - watershed_begin_[k]},
                          next_label);
  }
  cut_wide_parts(next_label);
  absorb_small_parts(body_label, next_label);
}

float ClusterRefiner::body_box_diagonal() const {
  int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}, hi[2] = {-1, -1};
  for (std::uint32_t cell : grid_.occupied_cells()) {
    if (residue_[cell]) continue;
    const int c = grid_.column(cell), r = grid_.row(cell);
    lo[0] = std::min(lo[0], c), hi[0] = std::max(hi[0], c), lo[1] = std::min(lo[1], r), hi[1] = std::max(hi[1], r);
  }
  if (hi[0] < 0) return 0;
  return grid_.cell() * cells_diagonal(hi[0] - lo[0] + 1, hi[1] - lo[1] + 1);
}

void ClusterRefiner::Moments::solve_axis() {
  if (n < 1) return;
  mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  // The major axis, at half the angle of (cxx - cyy, 2 cxy), from the half-angle formulas.
  const double d = cxx - cyy, r = std::sqrt(d * d + 4 * cxy * cxy);
  if (r == 0) {
    ux = 1, uy = 0;
    return;
  }
  const double cos2 = d / r;
  ux = std::sqrt(std::max(0.0, 0.5 * (1 + cos2))), uy = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1 - cos2))), cxy);
}

bool ClusterRefiner::one_label() const {
  const auto cells = grid_.occupied_cells();
  return std::all_of(cells.begin(), cells.end(), [&](std::uint32_t cell) { return label_[cell] == label_[cells[0]]; });
}

// The cluster as it came: its box is the one measured.
void ClusterRefiner::emit_whole(std::span<const std::uint32_t> members, const Box& box) {
  const std::uint32_t begin = std::uint32_t(part_points_.size());
  part_points_.insert(part_points_.end(), members.begin(), members.end());
  parts_.push_back(Part{begin, std::uint32_t(part_points_.size()), {box.lo[0], box.lo[1], box.lo[2]},
                        {box.hi[0], box.hi[1], box.hi[2]}, false});
}

// One part: the members outside residue cells.
void ClusterRefiner::emit_body(const clustering::CloudView& cloud, std::span<const std::uint32_t> members) {
  Box box{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
  const std::uint32_t begin = std::uint32_t(part_points_.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (residue_[grid_.cell_of(k)]) continue;
    const std::uint32_t i = members[k];
    part_points_.push_back(i);
    box.add(cloud.x(i), cloud.y(i), cloud.z(i));
  }
  const std::uint32_t end = std::uint32_t(part_points_.size());
  if (end > begin) parts_.push_back(Part{begin, end, {box.lo[0], box.lo[1], box.lo[2]}, {box.hi[0], box.hi[1], box.hi[2]}, false});
}

// Appends one Part per non-empty label, its points in the order of `members`; the parts'
// boxes are gathered in the same pass.
void ClusterRefiner::emit_parts(const clustering::CloudView& cloud, std::span<const std::uint32_t> members,
                                std::int32_t body_label, std::int32_t end_label) {
  // Sizes and cell spans counted by cells, not by points. A label whose cells span more than
  // join_max_width plus the cells at its ends is wider than that, so it can never join: its
  // points need no box.
  part_size_.assign(std::size_t(end_label) + 1, 0);
  label_cells_span_.assign(std::size_t(end_label), {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1});
  for (std::uint32_t cell : grid_.occupied_cells()) {
    const std::int32_t l = label_[cell];
    part_size_[std::size_t(l) + 1] += grid_.count(cell);
    if (l < 0) continue;
    auto& s = label_cells_span_[std::size_t(l)];
    s[0] = std::min(s[0], grid_.column(cell)), s[1] = std::min(s[1], grid_.row(cell));
    s[2] = std::max(s[2], grid_.column(cell)), s[3] = std::max(s[3], grid_.row(cell));
  }
  auto too_wide = [&](std::size_t l) {  // a cell of margin at each end for rounding at the borders
    const auto& s = label_cells_span_[l];
    if (s[2] < s[0]) return true;  // no cell, so no point to box (and the span's ends overflow int)
    const float inner = config_.join_max_width / grid_.cell();
    return float(s[2] - s[0] - 2) > inner || float(s[3] - s[1] - 2) > inner;
  };
  const std::uint32_t base = std::uint32_t(part_points_.size());
  std::uint32_t offset = base;
  for (std::size_t l = 0; l < std::size_t(end_label); ++l) {  // part_size_[l + 1]: where label l begins
    const std::uint32_t size = part_size_[l + 1];
    part_size_[l + 1] = offset;
    offset += size;
  }
  part_points_.resize(offset);
  part_boxes_.assign(std::size_t(end_label), Box{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}});
  {  // locals: the stores cannot alias them
    const std::int32_t* label = label_.data();
    std::uint32_t* points = part_points_.data();
    std::uint32_t* fill = part_size_.data() + 1;
    Box* boxes = part_boxes_.data();
    needs_box_.assign(std::size_t(end_label) + 1, 0);  // shifted by one, like fill: label -1 needs none
    for (std::size_t l = 0; l < std::size_t(end_label); ++l) needs_box_[l + 1] = !too_wide(l);
    const std::uint8_t* needs_box = needs_box_.data() + 1;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::int32_t l = label[grid_.cell_of(k)];
      const std::uint32_t i = members[k];
      points[fill[l]++] = i;
      if (needs_box[l]) {
        const float* p = cloud.data + std::size_t(i) * cloud.stride;
        boxes[l].add(p[0], p[1], p[2]);
      }
    }
  }
  std::uint32_t begin = base;
  for (std::int32_t l = 0; l < end_label; ++l) {
    const std::uint32_t end = part_size_[std::size_t(l) + 1];
    const bool residue = l < body_label;
    if (end > begin && !(residue && config_.ground_residue == ResidueMode::kDrop)) {
      const Box& box = part_boxes_[std::size_t(l)];
      parts_.push_back(Part{begin, end, {box.lo[0], box.lo[1], box.lo[2]}, {box.hi[0], box.hi[1], box.hi[2]}, residue,
                            needs_box_[std::size_t(l) + 1] == 0});
    }
    begin = end;
  }
}

// One cluster per join group: its parts' points ascending; clusters by their smallest point.
void ClusterRefiner::write_output(clustering::Clusters& out) {
  group_.resize(parts_.size());
  if (!config_.join)
    for (std::size_t p = 0; p < parts_.size(); ++p) group_[p] = std::int32_t(p);
  order_.resize(parts_.size());
  for (std::size_t p = 0; p < parts_.size(); ++p) order_[p] = std::uint32_t(p);
  auto root = [&](std::uint32_t p) {
    while (group_[p] != std::int32_t(p)) p = std::uint32_t(group_[p]);
    return p;
  };
  if (stats_.joins > 0) {  // else every part is its own group, in order already
    // By group, parts in order within one: (root << 32 | part) sorts as a stable sort by root.
    sort_keys_.resize(parts_.size());
    for (std::size_t p = 0; p < parts_.size(); ++p) sort_keys_[p] = (std::uint64_t(root(std::uint32_t(p))) << 32) | p;
    std::sort(sort_keys_.begin(), sort_keys_.end());
    for (std::size_t p = 0; p < parts_.size(); ++p) order_[p] = std::uint32_t(sort_keys_[p]);
  }
  // Each group's points, ascending: a single part whose points are in order already is read
  // where it lies; the others are merged and sorted in staged_.
  staged_.clear();
  outputs_.clear();
  for (std::size_t k = 0; k < order_.size();) {
    const std::uint32_t g = root(order_[k]);
    const std::size_t first = k;
    while (k < order_.size() && root(order_[k]) == g) ++k;
    const Part& lone = parts_[order_[first]];
    const std::uint32_t* begin = part_points_.data() + lone.begin;
    const std::uint32_t* end = part_points_.data() + lone.end;
    if (k - first > 1 || !std::is_sorted(begin, end)) {
      const std::size_t from = staged_.indices.size();
      for (std::size_t j = first; j < k; ++j)
        staged_.indices.insert(staged_.indices.end(), part_points_.begin() + parts_[order_[j]].begin,
                               part_points_.begin() + parts_[order_[j]].end);
      std::sort(staged_.indices.begin() + std::ptrdiff_t(from), staged_.indices.end());
      outputs_.push_back({from, staged_.indices.size(), true});
    } else {
      outputs_.push_back({lone.begin, lone.end, false});
    }
    if (outputs_.back().end - outputs_.back().begin < config_.min_points) outputs_.pop_back();
  }
  // Clusters by their smallest member.
  auto points_of = [&](const Output& o) { return (o.staged ? staged_.indices.data() : part_points_.data()) + o.begin; };
  // Clusters are disjoint and never empty, so their smallest members differ: one integer key each.
  sort_keys_.resize(outputs_.size());
  for (std::size_t c = 0; c < outputs_.size(); ++c) sort_keys_[c] = (std::uint64_t(*points_of(outputs_[c])) << 32) | c;
  std::sort(sort_keys_.begin(), sort_keys_.end());
  order_.resize(outputs_.size());
  for (std::size_t c = 0; c < outputs_.size(); ++c) order_[c] = std::uint32_t(sort_keys_[c]);
  out.clear();
  std::size_t total = 0;
  for (const Output& o : outputs_) total += o.end - o.begin;
  out.indices.reserve(total);
  out.offsets.reserve(outputs_.size() + 1);
  for (std::uint32_t c : order_) {
    const Output& o = outputs_[c];
    out.indices.insert(out.indices.end(), points_of(o), points_of(o) + (o.end - o.begin));
    out.offsets.push_back(std::uint32_t(out.indices.size()));
  }
}

}  // namespace pnlidar::refine
