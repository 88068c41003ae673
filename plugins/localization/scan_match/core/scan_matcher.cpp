#include "scan_matcher.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace pnlidar::localization {
namespace {

// A grid cell's integer coordinates packed into one key that sorts by x, then y.
constexpr std::int64_t kOffset = std::int64_t(1) << 31;
std::uint64_t cell_key(std::int64_t ix, std::int64_t iy) {
  return (std::uint64_t(ix + kOffset) << 32) | std::uint64_t(iy + kOffset);
}
std::int64_t key_x(std::uint64_t key) { return std::int64_t(key >> 32) - kOffset; }
std::int64_t key_y(std::uint64_t key) { return std::int64_t(key & 0xffffffffu) - kOffset; }

// One occupied cell of the map: the first point that fell in it (world frame, on the floor) and
// the normal of the line its neighbours form, where they form one.
struct MapCell {
  std::uint64_t key;
  float x, y;
  float nx = 0, ny = 0;
  bool has_normal = false;
  bool operator<(const MapCell& o) const { return key < o.key; }
};

// For each cell of a square around one place, the map point nearest to the cell's centre within
// `limit` (-1: none): the correspondence search of the match, one lookup per point.
struct NearestField {
  std::int64_t x0 = 0, y0 = 0;  // cell of column 0, row 0
  int side = 0;
  double cell = 0.1, limit = 0.5;
  std::vector<float> distance;
  std::vector<std::int32_t> nearest;
  bool empty() const { return nearest.empty(); }

  void reset(std::int64_t first_x, std::int64_t first_y, int cells, double cell_size, double truncation) {
    x0 = first_x, y0 = first_y, side = cells, cell = cell_size, limit = truncation;
    distance.assign(std::size_t(side) * std::size_t(side), float(truncation));
    nearest.assign(distance.size(), -1);
  }

  void splat(const MapCell& m, std::int32_t index) {
    const int reach = int(std::ceil(limit / cell));
    const int c0 = int(std::floor(double(m.x) / cell) - double(x0)), r0 = int(std::floor(double(m.y) / cell) - double(y0));
    for (int r = std::max(0, r0 - reach); r <= std::min(side - 1, r0 + reach); ++r) {
      const double dy = (double(y0 + r) + 0.5) * cell - m.y;
      const std::size_t row = std::size_t(r) * std::size_t(side);
      for (int c = std::max(0, c0 - reach); c <= std::min(side - 1, c0 + reach); ++c) {
        const double dx = (double(x0 + c) + 0.5) * cell - m.x;
        const float d = float(std::sqrt(dx * dx + dy * dy));
        if (d < distance[row + std::size_t(c)]) distance[row + std::size_t(c)] = d, nearest[row + std::size_t(c)] = index;
      }
    }
  }

  std::int32_t at(double x, double y) const {
    const std::int64_t c = std::int64_t(std::floor(x / cell)) - x0, r = std::int64_t(std::floor(y / cell)) - y0;
    if (c < 0 || r < 0 || c >= side || r >= side) return -1;
    return nearest[std::size_t(r) * std::size_t(side) + std::size_t(c)];
  }
};

}  // namespace

const char* to_string(MatchOutcome o) {
  switch (o) {
    case MatchOutcome::First: return "first";
    case MatchOutcome::Matched: return "matched";
    case MatchOutcome::TooFew: return "too_few";
    case MatchOutcome::NoFit: return "no_fit";
    case MatchOutcome::TooFar: return "too_far";
  }
  return "?";
}

std::optional<std::string> MatchRules::problem() const {
  if (!(min_z < max_z)) return "min_z must be below max_z";
  if (!(min_range >= 0 && min_range < max_range)) return "min_range must be >= 0 and below max_range";
  if (!(cell > 0)) return "cell must be > 0";
  if (!(max_correspondence > cell)) return "max_correspondence must be larger than cell";
  if (!(inlier_distance > 0 && inlier_distance <= max_correspondence))
    return "inlier_distance must be > 0 and at most max_correspondence";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(min_inlier_share >= 0 && min_inlier_share <= 1)) return "min_inlier_share must be in [0, 1]";
  if (min_points < 3) return "min_points must be >= 3";
  if (!(max_correction > 0)) return "max_correction must be > 0";
  if (!(max_turn_correction > 0)) return "max_turn_correction must be > 0";
  if (!(keyframe_distance >= 0)) return "keyframe_distance must be >= 0";
  if (!(keyframe_turn >= 0)) return "keyframe_turn must be >= 0";
  // The nearest-point field spans twice this on a side, 8 bytes a cell: 2,000 cells is 128 MB.
  if ((max_range + 2 * max_correspondence + max_correction) / cell > 2000)
    return "max_range must be at most 2000 cells, with max_correspondence twice and max_correction";
  return std::nullopt;
}

struct ScanMatcher::State {
  explicit State(MatchRules r) : rules(r) {}

  MatchRules rules;
  std::vector<MapCell> map;                               // sorted by key
  std::vector<std::uint32_t> stale;                       // scratch: cells whose normal is recomputed
  std::vector<std::array<float, 2>> scan;                 // usable points, sensor frame, one per cell
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;  // scratch
  std::vector<MapCell> new_cells;
  NearestField field;
  double field_x = 0, field_y = 0;  // where the field is centred
  bool map_changed = true;
  bool started = false;
  Pose2 last_odometry, last_pose, last_keyframe;
  MatchCounters counters;

  std::int64_t cell_of(double v) const { return std::int64_t(std::floor(v / rules.cell)); }
  void take_scan(const PointsView& view);
  bool add_to_map(const Pose2& pose);
  void update_normals();
  const MapCell* find(std::int64_t ix, std::int64_t iy) const;
  void build_field(const Pose2& around);
  Pose2 fit(Pose2 pose) const;
  double inlier_share(const Pose2& pose) const;
  MatchResult match(const Pose2& prediction);
};

// The scan's usable points projected on the floor, one per cell (the lowest-indexed).
void ScanMatcher::State::take_scan(const PointsView& view) {
  keys.clear();
  const double min_r2 = rules.min_range * rules.min_range, max_r2 = rules.max_range * rules.max_range;
  for (std::size_t i = 0; i < view.count; ++i) {
    const float* p = view.at(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (p[2] < rules.min_z || p[2] > rules.max_z) continue;
    const double r2 = double(p[0]) * p[0] + double(p[1]) * p[1];
    if (r2 < min_r2 || r2 > max_r2) continue;
    keys.emplace_back(cell_key(cell_of(p[0]), cell_of(p[1])), std::uint32_t(i));
  }
  std::sort(keys.begin(), keys.end());
  scan.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k > 0 && keys[k].first == keys[k - 1].first) continue;
    const float* p = view.at(keys[k].second);
    scan.push_back({p[0], p[1]});
  }
}

// Adds the cells the scan occupies that the map does not hold yet, placed at `pose`. True if
// any was new.
bool ScanMatcher::State::add_to_map(const Pose2& pose) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  new_cells.clear();
  for (const auto& p : scan) {
    const double wx = pose.x + c * p[0] - s * p[1], wy = pose.y + s * p[0] + c * p[1];
    const MapCell cell{cell_key(cell_of(wx), cell_of(wy)), float(wx), float(wy)};
    if (!std::binary_search(map.begin(), map.end(), cell)) new_cells.push_back(cell);
  }
  // Two of the scan's points may fall into one cell of the map: the first one is kept.
  std::stable_sort(new_cells.begin(), new_cells.end());
  new_cells.erase(std::unique(new_cells.begin(), new_cells.end(),
                              [](const MapCell& a, const MapCell& b) { return a.key == b.key; }),
                  new_cells.end());
  if (map.size() + new_cells.size() > rules.max_map_points)
    new_cells.resize(rules.max_map_points - std::min(rules.max_map_points, map.size()));
  if (new_cells.empty()) return false;
  const auto middle = map.insert(map.end(), new_cells.begin(), new_cells.end());
  std::inplace_merge(map.begin(), middle, map.end());
  update_normals();
  map_changed = true;
  return true;
}

const MapCell* ScanMatcher::State::find(std::int64_t ix, std::int64_t iy) const {
  const MapCell probe{cell_key(ix, iy), 0, 0};
  const auto it = std::lower_bound(map.begin(), map.end(), probe);
  return it != map.end() && it->key == probe.key ? &*it : nullptr;
}

// The normals of the new cells and of their neighbours: the principal axis of the map points
// within two cells, where they lie along a line.
void ScanMatcher::State::update_normals() {
  constexpr int kReach = 2;
  stale.clear();
  for (const MapCell& n : new_cells)
    for (std::int64_t dx = -kReach; dx <= kReach; ++dx)
      for (std::int64_t dy = -kReach; dy <= kReach; ++dy)
        if (const MapCell* m = find(key_x(n.key) + dx, key_y(n.key) + dy)) stale.push_back(std::uint32_t(m - map.data()));
  std::sort(stale.begin(), stale.end());
  stale.erase(std::unique(stale.begin(), stale.end()), stale.end());
  for (std::uint32_t i : stale) {
    MapCell& m = map[i];
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int count = 0;
    for (std::int64_t dx = -kReach; dx <= kReach; ++dx)
      for (std::int64_t dy = -kReach; dy <= kReach; ++dy)
        if (const MapCell* q = find(key_x(m.key) + dx, key_y(m.key) + dy)) {
          sx += q->x, sy += q->y, sxx += double(q->x) * q->x, syy += double(q->y) * q->y, sxy += double(q->x) * q->y;
          ++count;
        }
    m.has_normal = false;
    if (count < 3) continue;
    const double mx = sx / count, my = sy / count;
    Eigen::Matrix2d cov;
    cov << sxx / count - mx * mx, sxy / count - mx * my, sxy / count - mx * my, syy / count - my * my;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (eig.eigenvalues()[0] > 0.1 * eig.eigenvalues()[1]) continue;  // a blob, not a line
    m.nx = float(eig.eigenvectors()(0, 0)), m.ny = float(eig.eigenvectors()(1, 0));
    m.has_normal = true;
  }
}

// The nearest-point field over a square that holds every point of a scan taken near `around`.
void ScanMatcher::State::build_field(const Pose2& around) {
  const double reach = rules.max_range + 2 * rules.max_correspondence + rules.max_correction;
  const std::int64_t half = std::int64_t(std::ceil(reach / rules.cell));
  const std::int64_t cx = cell_of(around.x), cy = cell_of(around.y);
  field.reset(cx - half, cy - half, int(2 * half + 1), rules.cell, rules.max_correspondence);
  const std::int64_t margin = std::int64_t(std::ceil(rules.max_correspondence / rules.cell));
  const MapCell from{cell_key(cx - half - margin, -kOffset), 0, 0};
  for (auto it = std::lower_bound(map.begin(), map.end(), from); it != map.end() && key_x(it->key) <= cx + half + margin; ++it)
    if (std::abs(key_y(it->key) - cy) <= half + margin) field.splat(*it, std::int32_t(it - map.begin()));
  field_x = around.x, field_y = around.y;
  map_changed = false;
  ++counters.fields;
}

// Gauss-Newton on the points' distances to their nearest map points: along the map's normal
// where the map forms a line there (point to line), in both axes where it does not.
Pose2 ScanMatcher::State::fit(Pose2 pose) const {
  const double limit2 = rules.max_correspondence * rules.max_correspondence;
  for (int iteration = 0; iteration < rules.max_iterations; ++iteration) {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    auto add = [&](double r, const Eigen::Vector3d& j) { h += j * j.transpose(), g += j * r; };
    for (const auto& p : scan) {
      const double wx = pose.x + c * p[0] - s * p[1], wy = pose.y + s * p[0] + c * p[1];
      const std::int32_t i = field.at(wx, wy);
      if (i < 0) continue;
      const MapCell& m = map[std::size_t(i)];
      const double ex = wx - m.x, ey = wy - m.y;
      if (ex * ex + ey * ey > limit2) continue;
      const double dth_x = -s * p[0] - c * p[1], dth_y = c * p[0] - s * p[1];  // d(wx, wy)/d yaw
      if (m.has_normal) {
        add(m.nx * ex + m.ny * ey, {m.nx, m.ny, m.nx * dth_x + m.ny * dth_y});
      } else {
        add(ex, {1, 0, dth_x});
        add(ey, {0, 1, dth_y});
      }
    }
    h.diagonal() *= 1.0 + 1e-3;  // a little damping: a corridor leaves one direction unconstrained
    h.diagonal().array() += 1e-9;
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    if (!step.allFinite()) break;
    pose.x += step[0], pose.y += step[1], pose.yaw = wrap_angle(pose.yaw + step[2]);
    if (std::hypot(step[0], step[1]) < 1e-4 && std::abs(step[2]) < 1e-5) break;
  }
  return pose;
}

double ScanMatcher::State::inlier_share(const Pose2& pose) const {
  if (scan.empty()) return 0;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double limit2 = rules.inlier_distance * rules.inlier_distance;
  std::size_t inliers = 0;
  for (const auto& p : scan) {
    const double wx = pose.x + c * p[0] - s * p[1], wy = pose.y + s * p[0] + c * p[1];
    const std::int32_t i = field.at(wx, wy);
    if (i < 0) continue;
    const double ex = wx - map[std::size_t(i)].x, ey = wy - map[std::size_t(i)].y;
    inliers += ex * ex + ey * ey <= limit2;
  }
  return double(inliers) / double(scan.size());
}

MatchResult ScanMatcher::State::match(const Pose2& prediction) {
  MatchResult r;
  r.pose = prediction;
  r.points_used = scan.size();
  if (scan.size() < rules.min_points) {
    r.outcome = MatchOutcome::TooFew;
    return r;
  }
  // The field reaches max_correction beyond the sensor's range: rebuilt when the map grew or
  // the robot left the middle of it.
  if (map_changed || field.empty() || std::hypot(prediction.x - field_x, prediction.y - field_y) > rules.max_correction)
    build_field(prediction);
  const Pose2 found = fit(prediction);
  r.inlier_share = inlier_share(found);
  if (r.inlier_share < rules.min_inlier_share) {
    r.outcome = MatchOutcome::NoFit;
  } else if (distance(found, prediction) > rules.max_correction || turn(found, prediction) > rules.max_turn_correction) {
    r.outcome = MatchOutcome::TooFar;
  } else {
    r.outcome = MatchOutcome::Matched;
    r.pose = found;
  }
  return r;
}

ScanMatcher::ScanMatcher(MatchRules rules) : state_(std::make_unique<State>(rules)) {}
ScanMatcher::~ScanMatcher() = default;
ScanMatcher::ScanMatcher(ScanMatcher&&) noexcept = default;
ScanMatcher& ScanMatcher::operator=(ScanMatcher&&) noexcept = default;

MatchResult ScanMatcher::correct(const PointsView& view, const Pose2& odometry) {
  State& s = *state_;
  ++s.counters.scans;
  s.take_scan(view);
  const Pose2 prediction = s.started ? compose(s.last_pose, between(s.last_odometry, odometry)) : odometry;
  MatchResult r;
  if (s.map.empty()) {
    r.pose = prediction;
    r.outcome = MatchOutcome::First;
    r.points_used = s.scan.size();
  } else {
    r = s.match(prediction);
  }
  switch (r.outcome) {
    case MatchOutcome::Matched: {
      ++s.counters.matched;
      const double moved = distance(r.pose, prediction);
      s.counters.correction_sum += moved;
      s.counters.correction_max = std::max(s.counters.correction_max, moved);
      break;
    }
    case MatchOutcome::TooFew: ++s.counters.too_few; break;
    case MatchOutcome::NoFit: ++s.counters.no_fit; break;
    case MatchOutcome::TooFar: ++s.counters.too_far; break;
    case MatchOutcome::First: break;
  }
  // A scan that fit nothing still extends the map (a place never seen before fits nothing);
  // one the match would have moved too far does not, as it may be misplaced.
  const bool far_enough = s.map.empty() || distance(r.pose, s.last_keyframe) >= s.rules.keyframe_distance ||
                          turn(r.pose, s.last_keyframe) >= s.rules.keyframe_turn;
  if (r.outcome != MatchOutcome::TooFar && far_enough && s.add_to_map(r.pose)) {
    r.keyframe = true;
    s.last_keyframe = r.pose;
    ++s.counters.keyframes;
  }
  s.started = true;
  s.last_odometry = odometry;
  s.last_pose = r.pose;
  return r;
}

void ScanMatcher::reset() { state_ = std::make_unique<State>(state_->rules); }
std::size_t ScanMatcher::map_points() const { return state_->map.size(); }
const MatchCounters& ScanMatcher::counters() const { return state_->counters; }

}  // namespace pnlidar::localization
