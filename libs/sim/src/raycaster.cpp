#include "raycaster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pnlidar/sim/rng.hpp"

namespace pnlidar::sim::detail {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kElevationSlack = 1e-6;   // radians
constexpr double kSelfHit = 1e-6;          // metres; ignore hits at the sensor itself
constexpr std::uint32_t kNoRay = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kDynamicHashOffset = 0x80000000u;

// A uniform in [0, 1) that depends only on (ray, primitive): whether a beam passes through
// a pane or a mesh must not depend on the order in which candidates are tested.
double unit_hash(std::uint64_t ray_seed, std::uint32_t primitive) {
  return static_cast<double>(mix64(ray_seed ^ (0xd1b54a32d192ed03ULL * (primitive + 1ULL))) >> 11) *
         0x1.0p-53;
}

void expand(Box3f& box, const SimPoint& p, bool first) {
  const float v[3] = {p.x, p.y, p.z};
  for (int i = 0; i < 3; ++i) {
    box.min[i] = first ? v[i] : std::min(box.min[i], v[i]);
    box.max[i] = first ? v[i] : std::max(box.max[i], v[i]);
  }
}

}  // namespace

RayCaster::RayCaster(const SensorModel& sensor) : sensor_(sensor) {
  for (float elevation_deg : sensor_.elevation_deg) {
    const double e = elevation_deg * kPi / 180.0;
    ring_elevation_.push_back(e);
    ring_sin_.push_back(std::sin(e));
    ring_cos_.push_back(std::cos(e));
  }
  // The beam sweeps clockwise seen from above, as a Velodyne does, starting behind the
  // sensor so that the seam between sweeps is at the back.
  const int n = sensor_.columns;
  for (int c = 0; c < n; ++c) {
    const double azimuth = kPi - 2.0 * kPi * (c + 0.5) / n;
    column_cos_.push_back(std::cos(azimuth));
    column_sin_.push_back(std::sin(azimuth));
  }
  last_ray_of_owner_.reserve(64);
}

void RayCaster::bin(std::span<const Primitive> primitives, const Pose& pose, bool nearest_first,
                    Bins& bins) {
  const int columns = sensor_.columns;
  const int rings = sensor_.rings();
  const double columns_per_radian = columns / (2.0 * kPi);
  spans_.clear();
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const Primitive& primitive = primitives[i];
    const Aabb box = world_bounding_box(primitive);
    const HorizontalExtent extent = horizontal_extent(primitive, pose.x, pose.y);
    const double z_low = box.min.z() - pose.z;
    const double z_high = box.max.z() - pose.z;
    const double vertical_gap = std::max({0.0, z_low, -z_high});
    const double nearest = std::hypot(extent.nearest, vertical_gap);
    if (nearest > sensor_.max_range) continue;

    const double lowest = z_low >= 0.0 ? std::atan2(z_low, extent.farthest) : std::atan2(z_low, extent.nearest);
    const double highest = z_high >= 0.0 ? std::atan2(z_high, extent.nearest) : std::atan2(z_high, extent.farthest);
    int first_ring = 0;
    while (first_ring < rings && ring_elevation_[first_ring] < lowest - kElevationSlack) ++first_ring;
    int last_ring = rings - 1;
    while (last_ring >= 0 && ring_elevation_[last_ring] > highest + kElevationSlack) --last_ring;
    if (first_ring > last_ring) continue;

    int first_column = 0;
    int last_column = columns - 1;
    if (!extent.surrounds_viewpoint) {
      // Column c looks along azimuth pi - 2 pi (c + 0.5) / n; invert that for both edges and
      // keep one column of slack on either side against rounding.
      const double centre = extent.azimuth_centre - pose.yaw;
      const double u_left = (kPi - (centre + extent.azimuth_above)) * columns_per_radian - 0.5;
      const double u_right = (kPi - (centre - extent.azimuth_below)) * columns_per_radian - 0.5;
      const int from = static_cast<int>(std::floor(u_left));
      const int to = static_cast<int>(std::ceil(u_right));
      if (to - from + 1 < columns) {
        first_column = from;
        last_column = to;
      }
    }
    // Rounded down to float, so that the early exit never skips a primitive it should test.
    const float nearest_bound = static_cast<float>(std::max(0.0, nearest - 1e-4));
    spans_.push_back({{static_cast<std::uint32_t>(i), nearest_bound,
                       static_cast<std::uint8_t>(first_ring), static_cast<std::uint8_t>(last_ring)},
                      first_column,
                      last_column});
  }
  if (nearest_first) {
    std::sort(spans_.begin(), spans_.end(), [](const Span& a, const Span& b) {
      if (a.candidate.nearest != b.candidate.nearest) return a.candidate.nearest < b.candidate.nearest;
      return a.candidate.primitive < b.candidate.primitive;
    });
  }

  auto wrap = [columns](int c) { return ((c % columns) + columns) % columns; };
  bins.begin.assign(static_cast<std::size_t>(columns) + 1, 0);
  for (const Span& span : spans_) {
    for (int c = span.first_column; c <= span.last_column; ++c) ++bins.begin[wrap(c) + 1];
  }
  for (int c = 0; c < columns; ++c) bins.begin[c + 1] += bins.begin[c];
  // Headroom, so that a little more clutter in a later frame does not reallocate.
  const std::size_t needed = bins.begin[columns];
  if (needed > bins.entries.capacity()) bins.entries.reserve(2 * needed);
  bins.entries.resize(needed);
  fill_.assign(bins.begin.begin(), bins.begin.end() - 1);
  for (const Span& span : spans_) {
    for (int c = span.first_column; c <= span.last_column; ++c) {
      bins.entries[fill_[wrap(c)]++] = span.candidate;
    }
  }
}

bool RayCaster::static_bins_valid(const SceneView& scene, const Pose& pose) const {
  return has_static_bins_ && binned_statics_ == scene.statics.data() &&
         binned_static_count_ == scene.statics.size() && binned_pose_.x == pose.x &&
         binned_pose_.y == pose.y && binned_pose_.z == pose.z && binned_pose_.yaw == pose.yaw;
}

void RayCaster::cast(const SceneView& scene, const Pose& pose, std::uint64_t frame_seed,
                     Frame& out, std::vector<OwnerStats>& stats) {
  // A still robot sees the same static bins every frame.
  if (!static_bins_valid(scene, pose)) {
    bin(scene.statics, pose, true, static_bins_);
    binned_statics_ = scene.statics.data();
    binned_static_count_ = scene.statics.size();
    binned_pose_ = pose;
    has_static_bins_ = true;
  }
  bin(scene.dynamics, pose, false, dynamic_bins_);

  const std::size_t rays = sensor_.rays_per_sweep();
  out.points.clear();
  out.instance.clear();
  out.point_class.clear();
  out.static_object.clear();
  out.points.reserve(rays);
  out.instance.reserve(rays);
  out.point_class.reserve(rays);
  out.static_object.reserve(rays);
  stats.assign(scene.dynamic_objects, OwnerStats{});
  last_ray_of_owner_.assign(scene.dynamic_objects, kNoRay);

  const int columns = sensor_.columns;
  const int rings = sensor_.rings();
  const double yaw_cos = std::cos(pose.yaw);
  const double yaw_sin = std::sin(pose.yaw);
  const double sweep_period = 1.0 / sensor_.rate_hz;
  Beam beam{{pose.x, pose.y, pose.z}, Vector3::Zero(), 0, 0, 0};
  for (int c = 0; c < columns; ++c) {
    const double world_cos = column_cos_[c] * yaw_cos - column_sin_[c] * yaw_sin;
    const double world_sin = column_sin_[c] * yaw_cos + column_cos_[c] * yaw_sin;
    const Candidate* dynamic_begin = dynamic_bins_.entries.data() + dynamic_bins_.begin[c];
    const Candidate* dynamic_end = dynamic_bins_.entries.data() + dynamic_bins_.begin[c + 1];
    const Candidate* static_begin = static_bins_.entries.data() + static_bins_.begin[c];
    const Candidate* static_end = static_bins_.entries.data() + static_bins_.begin[c + 1];
    const float time = static_cast<float>(sweep_period * c / columns);
    for (int r = 0; r < rings; ++r) {
      beam.ring = r;
      beam.id = static_cast<std::uint32_t>(c * rings + r);
      beam.seed = derive_seed(frame_seed, beam.id);
      beam.direction = {ring_cos_[r] * world_cos, ring_cos_[r] * world_sin, ring_sin_[r]};
      Hit hit = hit_floor_or_ceiling(scene, beam);
      hit_dynamic(scene, beam, dynamic_begin, dynamic_end, stats, hit);
      hit_static(scene, beam, static_begin, static_end, hit);
      emit(scene, beam, hit, c, time, out, stats);
    }
  }
}

RayCaster::Hit RayCaster::hit_floor_or_ceiling(const SceneView& scene, const Beam& beam) const {
  Hit hit{sensor_.max_range};
  const double dz = beam.direction.z();
  if (dz < 0.0) {
    const double t = -beam.origin.z() / dz;
    if (t < hit.t) hit = {t, HitKind::floor};
  } else if (scene.has_ceiling && dz > 0.0) {
    const double t = (scene.ceiling_z - beam.origin.z()) / dz;
    if (t < hit.t) hit = {t, HitKind::ceiling};
  }
  return hit;
}

void RayCaster::hit_dynamic(const SceneView& scene, const Beam& beam, const Candidate* begin,
                            const Candidate* end, std::vector<OwnerStats>& stats, Hit& hit) {
  // Every candidate is tested, nearer than the current hit or not.
  for (const Candidate* candidate = begin; candidate != end; ++candidate) {
    if (beam.ring < candidate->first_ring || beam.ring > candidate->last_ring) continue;
    const Primitive& primitive = scene.dynamics[candidate->primitive];
    const std::int32_t owner = primitive.surface.owner;
    const bool counted = last_ray_of_owner_[owner] == beam.id;
    double t = 0.0;
    if (!intersect(primitive, beam.origin, beam.direction, kSelfHit,
                   counted ? hit.t : sensor_.max_range, t)) {
      continue;
    }
    if (!counted) {
      last_ray_of_owner_[owner] = beam.id;
      if (t >= sensor_.min_range) ++stats[owner].unoccluded_rays;
    }
    if (t >= hit.t) continue;
    if (primitive.surface.transmission > 0.0f &&
        unit_hash(beam.seed, candidate->primitive + kDynamicHashOffset) < primitive.surface.transmission) {
      continue;
    }
    hit = {t, HitKind::primitive, &primitive};
  }
}

void RayCaster::hit_static(const SceneView& scene, const Beam& beam, const Candidate* begin,
                           const Candidate* end, Hit& hit) const {
  for (const Candidate* candidate = begin; candidate != end; ++candidate) {
    if (candidate->nearest > hit.t) break;  // sorted: nothing further on can be nearer
    if (beam.ring < candidate->first_ring || beam.ring > candidate->last_ring) continue;
    const Primitive& primitive = scene.statics[candidate->primitive];
    double t = 0.0;
    if (!intersect(primitive, beam.origin, beam.direction, kSelfHit, hit.t, t)) continue;
    const Surface& surface = primitive.surface;
    if (surface.grazing_cos > 0.0f) {
      const Vector3 normal = surface_normal(primitive, beam.origin + t * beam.direction);
      if (std::abs(normal.dot(beam.direction)) < surface.grazing_cos) {
        hit = {t, HitKind::absorbed};  // mirrored away: nothing comes back
        continue;
      }
    }
    if (surface.transmission > 0.0f && unit_hash(beam.seed, candidate->primitive) < surface.transmission) {
      continue;
    }
    hit = {t, HitKind::primitive, &primitive};
  }
}

void RayCaster::emit(const SceneView& scene, const Beam& beam, const Hit& hit, int column,
                     float time, Frame& out, std::vector<OwnerStats>& stats) const {
  if (hit.kind == HitKind::none || hit.kind == HitKind::absorbed || hit.t < sensor_.min_range) return;
  SplitMix64 rng(beam.seed);
  if (rng.uniform() < sensor_.dropout_prob) return;
  const double range = hit.t + sensor_.range_noise_sigma * rng.normal();
  if (range <= 0.0) return;

  const Surface* surface = nullptr;
  Vector3 normal;
  switch (hit.kind) {
    case HitKind::floor:
      surface = &scene.floor;
      normal = Vector3::UnitZ();
      break;
    case HitKind::ceiling:
      surface = &scene.ceiling;
      normal = -Vector3::UnitZ();
      break;
    default:
      surface = &hit.primitive->surface;
      normal = surface_normal(*hit.primitive, beam.origin + hit.t * beam.direction);
      break;
  }
  const double incidence = std::abs(normal.dot(beam.direction));
  const double intensity = std::min(255.0, std::floor(255.0 * surface->reflectivity * incidence + 0.5));
  const int r = beam.ring;
  const SimPoint point{static_cast<float>(range * ring_cos_[r] * column_cos_[column]),
                       static_cast<float>(range * ring_cos_[r] * column_sin_[column]),
                       static_cast<float>(range * ring_sin_[r]),
                       static_cast<float>(intensity),
                       time,
                       static_cast<std::uint16_t>(r),
                       0};
  out.points.push_back(point);
  out.instance.push_back(surface->owner >= 0 ? surface->owner + 1 : 0);
  out.point_class.push_back(static_cast<std::uint8_t>(surface->point_class));
  out.static_object.push_back(surface->static_object);
  if (surface->owner >= 0) {
    OwnerStats& owner = stats[surface->owner];
    expand(owner.hit_box, point, owner.points == 0);
    ++owner.points;
    owner.point_sum[0] += point.x;
    owner.point_sum[1] += point.y;
    owner.point_sum[2] += point.z;
  }
}

}  // namespace pnlidar::sim::detail
