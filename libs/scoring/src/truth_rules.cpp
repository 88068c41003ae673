#include "pnlidar/scoring/truth_rules.h"

#include <algorithm>
#include <cmath>

namespace pnlidar::eval {

namespace {

bool listed(const std::vector<std::string>& list, std::string_view cls) {
  return std::find(list.begin(), list.end(), cls) != list.end();
}

}  // namespace

TruthRole truth_role(std::string_view cls, const TruthRules& rules) {
  if (listed(rules.classes, cls)) return TruthRole::Human;
  return listed(rules.ignore_classes, cls) ? TruthRole::Ignored : TruthRole::Other;
}

std::optional<TruthBox> truth_box(const TruthObject& object, const TruthRules& rules) {
  const TruthRole role = truth_role(object.cls, rules);
  if (role == TruthRole::Other) return std::nullopt;
  const double range = std::hypot(object.centroid[0], object.centroid[1]);
  const bool scored = role == TruthRole::Human && object.visibility <= rules.max_visibility &&
                      object.point_count >= rules.min_points && range >= rules.min_range_m &&
                      (rules.max_range_m == 0 || range <= rules.max_range_m);
  return TruthBox{object.box, range, !scored};
}

}  // namespace pnlidar::eval
