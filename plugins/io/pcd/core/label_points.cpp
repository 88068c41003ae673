#include "label_points.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace pnlidar::pcd {

namespace {

float slack(float v) { return std::fabs(v) * 5e-6f + 1e-6f; }

}  // namespace

bool inside_label_box(const LcasLabel& l, float x, float y, float z) {
  const float p[3] = {x, y, z};
  for (int a = 0; a < 3; ++a)
    if (p[a] < l.min[a] - slack(l.min[a]) || p[a] > l.max[a] + slack(l.max[a])) return false;
  return true;
}

std::vector<LabelMatch> match_labels_to_points(const Scan& scan, const std::vector<LcasLabel>& labels) {
  std::vector<LabelMatch> out(labels.size());
  const bool has_ids = !scan.instance.empty();
  // label -> (instance id -> points of that id inside the label's box)
  std::vector<std::map<std::int32_t, std::uint32_t>> overlap(labels.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const ScanPoint& p = scan.points[i];
    for (std::size_t k = 0; k < labels.size(); ++k) {
      if (!inside_label_box(labels[k], p.x, p.y, p.z)) continue;
      ++out[k].point_count;
      if (has_ids && scan.instance[i] != 0) ++overlap[k][scan.instance[i]];
    }
  }
  if (!has_ids) return out;

  std::map<std::int32_t, std::uint32_t> id_points;
  for (std::int32_t id : scan.instance)
    if (id != 0) ++id_points[id];
  // (overlap, label, id), largest overlap first; ties by label order then id: deterministic.
  std::vector<std::tuple<std::uint32_t, std::size_t, std::int32_t>> pairs;
  for (std::size_t k = 0; k < labels.size(); ++k)
    for (auto [id, n] : overlap[k]) pairs.emplace_back(n, k, id);
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  std::vector<bool> label_done(labels.size(), false);
  std::set<std::int32_t> id_taken;
  for (auto [n, k, id] : pairs) {
    if (label_done[k] || id_taken.count(id)) continue;
    label_done[k] = true;
    id_taken.insert(id);
    out[k].instance = id;
    out[k].point_count = id_points[id];
  }
  return out;
}

}  // namespace pnlidar::pcd
