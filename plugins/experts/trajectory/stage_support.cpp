#include "stage_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "pnlidar/types/floor_transform.h"

namespace pnlidar::plugins::trajectory {

void declare_max_track_samples(Contract& c) {
  c.param<std::int64_t>("max_track_samples", 0)
      .at_least(0)
      .doc("samples one track gives in all (0: no limit). A still object watched for minutes otherwise gives "
           "thousands of near-copies of one cluster, and one round's quota comes from one object");
  c.param<double>("min_sample_interval", 0.0)
      .at_least(0)
      .unit("s")
      .doc("at least this long between two samples of one track (0: every accepted cluster), so that a still "
           "track gives samples of different moments rather than near-copies of consecutive scans");
}

void declare_max_entries(Contract& c) {
  c.param<std::int64_t>("max_entries", 600)
      .range(2, 1000000)
      .doc("observed frames buffered per track (one per cluster that updated it; coasting adds none); the "
           "oldest go first, and the tests see only what is buffered");
}

void declare_motion_tests(Contract& c) {
  const tx::PositiveRules d;
  c.param<double>("min_duration", d.min_duration)
      .at_least(0)
      .unit("s")
      .doc("K dt of eq. 10: the buffered entries span at least this long (last stamp minus first)");
  c.param<double>("min_path", d.min_path)
      .at_least(0)
      .unit("m")
      .doc("r_min of eq. 10: the sum of the steps between buffered entries is at least this");
  c.param<double>("min_speed", d.min_speed)
      .at_least(0)
      .unit("m/s")
      .doc("v_min of eq. 11: the mean of hypot(vx, vy) over the entries is at least this");
  c.param<double>("max_speed", d.max_speed)
      .above(0)
      .unit("m/s")
      .doc("v_max of eq. 11 (the paper's 1.4; the authors' code uses 1.0): the mean speed is at most this");
  c.param<double>("max_variance", d.max_variance)
      .above(0)
      .unit("m^2")
      .doc("sigma_max^2 of eq. 12: the mean of var_x + var_y over the entries is at most this");
}

tx::PositiveRules motion_tests_from(const Params& p) {
  tx::PositiveRules r;
  r.min_duration = p.get<double>("min_duration");
  r.min_path = p.get<double>("min_path");
  r.min_speed = p.get<double>("min_speed");
  r.max_speed = p.get<double>("max_speed");
  r.max_variance = p.get<double>("max_variance");
  return r;
}

void validate_motion_tests(const Params& p, std::vector<ParamIssue>& issues) {
  if (auto problem = motion_tests_from(p).problem()) issues.push_back({"min_speed", *problem});
}

namespace {

void check_cluster(const TrackPoint& point, std::int64_t track, std::uint64_t seq, std::size_t clusters) {
  if (point.sequence != seq || point.cluster < 0) return;
  if (std::size_t(point.cluster) >= clusters)
    throw std::runtime_error(
        fmt::format("frame {}: track {} was updated by cluster {}, but the detections judge {} clusters: the "
                    "tracker and the classifier did not read the same cluster list",
                    seq, track, point.cluster, clusters));
}

// The box's floor footprint in the world frame: the bounds of its eight corners there, so that
// a turned sensor widens the footprint rather than narrowing it.
void set_footprint(tx::TrackEntry& e, const Box3& box, const FrameHeader& header) {
  const tx::Footprint f = world_footprint(box, floor_transform_of(header));
  e.min_x = f.min_x, e.max_x = f.max_x, e.min_y = f.min_y, e.max_y = f.max_y;
  e.has_footprint = std::isfinite(e.min_x) && std::isfinite(e.max_x) && std::isfinite(e.min_y) && std::isfinite(e.max_y);
}

tx::TrackEntry entry_of(const TrackPoint& p, const Detections& d) {
  tx::TrackEntry e;
  e.sequence = p.sequence;
  e.stamp = p.stamp;
  e.x = p.x, e.y = p.y, e.vx = p.vx, e.vy = p.vy;
  e.var_x = p.var_x, e.var_y = p.var_y;
  e.cluster = p.cluster;
  e.probability = d.probability[std::size_t(p.cluster)];
  e.human = d.human[std::size_t(p.cluster)] != 0;
  if (d.clusters && std::size_t(p.cluster) < d.clusters->boxes.size()) {
    const Box3& box = d.clusters->boxes[std::size_t(p.cluster)];
    e.height = box.max[2] - box.min[2];
    e.width = std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1]);
    set_footprint(e, box, d.header);
  }
  return e;
}

}  // namespace

void check_frame(const TrackList& tracks, const Detections& d, bool need_features) {
  const std::uint64_t seq = tracks.header.sequence;
  if (d.header.sequence != seq)
    throw std::runtime_error(fmt::format("the tracks are of frame {} but the detections of frame {}: both must come "
                                         "from the same cluster stream, frame by frame",
                                         seq, d.header.sequence));
  const std::size_t n = d.probability.size();
  if (d.human.size() != n)
    throw std::runtime_error(
        fmt::format("frame {}: the detections have {} probabilities but {} decisions", seq, n, d.human.size()));
  if (d.clusters && d.clusters->size() != n)
    throw std::runtime_error(
        fmt::format("frame {}: the detections judge {} clusters, but their cluster list has {}", seq, n,
                    d.clusters->size()));
  if (need_features) {
    if (!d.features)
      throw std::runtime_error(fmt::format("frame {}: the detections carry no feature matrix: samples need the rows", seq));
    const FeatureMatrix& fm = *d.features;
    if (fm.header.sequence != seq || fm.rows() != n || fm.values.size() != fm.rows() * fm.dimension)
      throw std::runtime_error(fmt::format(
          "frame {}: the detections' features (frame {}, {} values of dimension {}) are not one row per each of "
          "its {} clusters",
          seq, fm.header.sequence, fm.values.size(), fm.dimension, n));
  }
  for (const TrackState& t : tracks.tracks) check_cluster(t.now, t.id, seq, n);
  for (const TrackHistory& h : tracks.ended)
    for (auto it = h.points.rbegin(); it != h.points.rend() && it->sequence >= seq; ++it)
      check_cluster(*it, h.id, seq, n);
}

void feed(tx::TrajectoryExpert& expert, const TrackList& tracks, const Detections& d, bool with_rows) {
  const std::uint64_t seq = tracks.header.sequence;
  auto hand_over = [&](std::int64_t id, const TrackPoint* p, bool ended) {
    if (p && (p->sequence != seq || p->cluster < 0)) p = nullptr;
    if (!p) return expert.track(id, nullptr, {}, ended);
    const tx::TrackEntry e = entry_of(*p, d);
    const std::span<const float> row =
        with_rows ? d.features->row(std::size_t(p->cluster)) : std::span<const float>();
    expert.track(id, &e, row, ended);
  };
  for (const TrackState& t : tracks.tracks) hand_over(t.id, &t.now, false);
  for (const TrackHistory& h : tracks.ended)
    hand_over(h.id, h.points.empty() ? nullptr : &h.points.back(), true);
}

void FeatureSetGuard::announce(const std::optional<FeatureSetDescription>& announced) {
  if (!announced) return;  // the first frame fixes the set
  signature_ = announced->signature;
  dimension_ = announced->dimension;
  from_ = "the detections input's announcement";
}

void FeatureSetGuard::check(const FeatureMatrix& fm) {
  if (!signature_) {
    signature_ = fm.signature, dimension_ = fm.dimension;
    from_ = fmt::format("frame {}", fm.header.sequence);
    return;
  }
  if (fm.signature != *signature_ || fm.dimension != dimension_)
    throw std::runtime_error(fmt::format("frame {}: features '{}' (dimension {}) differ from '{}' (dimension {}) of {}",
                                         fm.header.sequence, fm.signature, fm.dimension, *signature_, dimension_,
                                         from_));
}

SampleBatch& start_batch(FrameContext& f, const FrameHeader& header, const FeatureSetGuard& set) {
  SampleBatch& batch = f.emplace<SampleBatch>("samples");
  batch.header = header;
  batch.signature = set.signature();
  batch.dimension = set.dimension();
  return batch;
}

void add_sample(SampleBatch& batch, std::span<const float> row, std::int8_t label, const SampleOrigin& origin) {
  batch.values.insert(batch.values.end(), row.begin(), row.end());
  batch.labels.push_back(label);
  batch.origins.push_back(origin);
}

FloorTransform floor_transform_of(const FrameHeader& header) {
  return FloorTransform(header.has_pose ? header.sensor_pose : Pose3{});
}

tx::Footprint world_footprint(const Box3& box, const FloorTransform& to_world) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(box.min[std::size_t(k)]) || !std::isfinite(box.max[std::size_t(k)]))
      return {inf, inf, -inf, -inf};  // a box with a NaN side has no footprint
  tx::Footprint f{inf, inf, -inf, -inf};
  for (int corner = 0; corner < 8; ++corner) {
    double wx = 0, wy = 0;
    to_world.apply((corner & 1) ? box.max[0] : box.min[0], (corner & 2) ? box.max[1] : box.min[1],
                   (corner & 4) ? box.max[2] : box.min[2], wx, wy);
    f.min_x = std::min(f.min_x, wx), f.max_x = std::max(f.max_x, wx);
    f.min_y = std::min(f.min_y, wy), f.max_y = std::max(f.max_y, wy);
  }
  return f;
}

nlohmann::json counters_json(const tx::ExpertCounters& c) {
  return {{"tracks", c.tracks},
          {"trajectories_judged", c.trajectories_judged},
          {"trajectories_accepted", c.trajectories_accepted},
          {"judgements", c.judgements},
          {"accepted_judgements", c.accepted_judgements},
          {"failed", {{"path", c.failed_path}, {"speed", c.failed_speed}, {"variance", c.failed_variance}, {"spread", c.failed_spread},
                      {"moved_since_birth", c.failed_moved_since_birth}, {"too_young", c.failed_too_young},
                      {"grown_since_birth", c.failed_grown_since_birth}}},
          {"spaced_out", c.spaced_out},
          {"contradicted", c.contradicted},
          {"samples", c.samples},
          {"dropped_entries", c.dropped_entries}};
}

}  // namespace pnlidar::plugins::trajectory
