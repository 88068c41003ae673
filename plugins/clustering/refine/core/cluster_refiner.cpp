#include "cluster_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pnlidar::refine {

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
    Extent extent;
    bool all_finite = true;
    for (std::uint32_t i : given) {
      if (i >= cloud.size)
        throw std::out_of_range("cluster " + std::to_string(k) + " holds point " + std::to_string(i) + " of a cloud of " +
                                std::to_string(cloud.size) + " points");
      const bool finite = std::isfinite(cloud.x(i)) && std::isfinite(cloud.y(i)) && std::isfinite(cloud.z(i));
      all_finite = all_finite && finite;
      if (finite) extent.add(cloud.x(i), cloud.y(i), cloud.z(i));
    }
    if (!all_finite) {
      finite_.clear();
      for (std::uint32_t i : given)
        if (std::isfinite(cloud.x(i)) && std::isfinite(cloud.y(i)) && std::isfinite(cloud.z(i))) finite_.push_back(i);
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
    emit_whole(cloud, members);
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
    emit_body(cloud, members, residue > 0);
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
  emit_parts(cloud, members, body_label, next_label);
}

// The body (all but the residue) in its 8-connected components; components wider than a
// person go through the watershed, and its parts still that wide through the body cut.
void ClusterRefiner::split_body(std::int32_t& next_label) {
  const std::int32_t body_label = next_label;
  label_components(false, next_label);
  const std::int32_t components_end = next_label;
  footprint_widths(body_label, components_end);
  component_widths_.assign(widths_.begin(), widths_.end());  // widths_ is reused below
  parent_.assign(grid_.cells(), -1);
  peak_of_label_.clear();
  peak_first_label_ = next_label;
  for (std::int32_t c = body_label; c < components_end; ++c)
    if (component_widths_[std::size_t(c - body_label)] > config_.split_min_width) watershed_component(c, next_label);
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
  return grid_.cell() * std::hypot(float(hi[0] - lo[0] + 1), float(hi[1] - lo[1] + 1));
}

void ClusterRefiner::Moments::solve_axis() {
  if (n < 1) return;
  mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  ux = std::cos(angle), uy = std::sin(angle);
}

void ClusterRefiner::emit_whole(const clustering::CloudView& cloud, std::span<const std::uint32_t> members) {
  Part part{std::uint32_t(part_points_.size()), 0, {1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}, false};
  for (std::uint32_t i : members) {
    part_points_.push_back(i);
    const float xyz[3] = {cloud.x(i), cloud.y(i), cloud.z(i)};
    for (int a = 0; a < 3; ++a) part.lo[a] = std::min(part.lo[a], xyz[a]), part.hi[a] = std::max(part.hi[a], xyz[a]);
  }
  part.end = std::uint32_t(part_points_.size());
  parts_.push_back(part);
}

// One part: the members outside residue cells (all of them when `has_residue` is false).
void ClusterRefiner::emit_body(const clustering::CloudView& cloud, std::span<const std::uint32_t> members, bool has_residue) {
  if (!has_residue) {
    emit_whole(cloud, members);
    return;
  }
  Part part{std::uint32_t(part_points_.size()), 0, {1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}, false};
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (residue_[grid_.cell_of(k)]) continue;
    const std::uint32_t i = members[k];
    part_points_.push_back(i);
    const float xyz[3] = {cloud.x(i), cloud.y(i), cloud.z(i)};
    for (int a = 0; a < 3; ++a) part.lo[a] = std::min(part.lo[a], xyz[a]), part.hi[a] = std::max(part.hi[a], xyz[a]);
  }
  part.end = std::uint32_t(part_points_.size());
  if (part.end > part.begin) parts_.push_back(part);
}

// Appends one Part per non-empty label, its points in the order of `members`.
void ClusterRefiner::emit_parts(const clustering::CloudView& cloud, std::span<const std::uint32_t> members,
                                std::int32_t body_label, std::int32_t end_label) {
  part_size_.assign(std::size_t(end_label) + 1, 0);
  for (std::size_t k = 0; k < members.size(); ++k) ++part_size_[std::size_t(label_[grid_.cell_of(k)]) + 1];
  const std::uint32_t base = std::uint32_t(part_points_.size());
  std::uint32_t offset = base;
  for (std::size_t l = 0; l < std::size_t(end_label); ++l) {  // part_size_[l]: where label l begins
    const std::uint32_t size = part_size_[l + 1];
    part_size_[l + 1] = offset;
    offset += size;
  }
  part_points_.resize(offset);
  for (std::size_t k = 0; k < members.size(); ++k) part_points_[part_size_[std::size_t(label_[grid_.cell_of(k)]) + 1]++] = members[k];
  std::uint32_t begin = base;
  for (std::int32_t l = 0; l < end_label; ++l) {
    const std::uint32_t end = part_size_[std::size_t(l) + 1];
    const bool residue = l < body_label;
    if (end > begin && !(residue && config_.ground_residue == ResidueMode::kDrop)) {
      Part part{begin, end, {1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}, residue};
      for (std::uint32_t p = begin; p < end; ++p) {
        const float xyz[3] = {cloud.x(part_points_[p]), cloud.y(part_points_[p]), cloud.z(part_points_[p])};
        for (int a = 0; a < 3; ++a) part.lo[a] = std::min(part.lo[a], xyz[a]), part.hi[a] = std::max(part.hi[a], xyz[a]);
      }
      parts_.push_back(part);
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
  std::stable_sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) { return root(a) < root(b); });
  staged_.clear();
  for (std::size_t k = 0; k < order_.size();) {
    const std::size_t first = staged_.indices.size();
    const std::uint32_t g = root(order_[k]);
    for (; k < order_.size() && root(order_[k]) == g; ++k) {
      const Part& part = parts_[order_[k]];
      staged_.indices.insert(staged_.indices.end(), part_points_.begin() + part.begin, part_points_.begin() + part.end);
    }
    if (!std::is_sorted(staged_.indices.begin() + std::ptrdiff_t(first), staged_.indices.end()))
      std::sort(staged_.indices.begin() + std::ptrdiff_t(first), staged_.indices.end());
    if (staged_.indices.size() - first < config_.min_points) staged_.indices.resize(first);
    else staged_.offsets.push_back(std::uint32_t(staged_.indices.size()));
  }
  order_.resize(staged_.size());
  for (std::size_t c = 0; c < staged_.size(); ++c) order_[c] = std::uint32_t(c);
  std::sort(order_.begin(), order_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return staged_.members(a)[0] < staged_.members(b)[0]; });
  out.clear();
  out.indices.reserve(staged_.indices.size());
  for (std::uint32_t c : order_) {
    const auto m = staged_.members(c);
    out.indices.insert(out.indices.end(), m.begin(), m.end());
    out.offsets.push_back(std::uint32_t(out.indices.size()));
  }
}

}  // namespace pnlidar::refine
