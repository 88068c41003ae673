#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry.hpp"
#include "pnlidar/sim/frame.hpp"
#include "pnlidar/sim/sensor.hpp"

namespace pnlidar::sim::detail {

struct SceneView {
  std::span<const Primitive> statics;   // never change between frames
  std::span<const Primitive> dynamics;  // posed for this frame
  std::size_t dynamic_objects = 0;      // owners of the dynamic primitives are 0..this-1
  Surface floor;                        // the plane z = 0
  bool has_ceiling = false;
  double ceiling_z = 0.0;
  Surface ceiling;
};

// What the sweep saw of one dynamic object.
struct OwnerStats {
  std::uint32_t points = 0;
  std::uint32_t unoccluded_rays = 0;
  Box3f hit_box;
  std::array<double, 3> point_sum{0.0, 0.0, 0.0};
};

// Casts one sweep of beams into a scene. Primitives are binned by the azimuth columns and
// rings they can cover as seen from the sensor, so that each beam is tested only against the
// few that could meet it, and static ones nearest-first with an early exit.
class RayCaster {
 public:
  explicit RayCaster(const SensorModel& sensor);

  // Appends nothing to `out` but points and their labels (cleared first); `stats` gets one
  // entry per dynamic object.
  void cast(const SceneView& scene, const Pose& pose, std::uint64_t frame_seed, Frame& out,
            std::vector<OwnerStats>& stats);

 private:
  struct Candidate {
    std::uint32_t primitive;
    float nearest;  // lower bound on the distance from the sensor to any point of it
    std::uint8_t first_ring;
    std::uint8_t last_ring;
  };
  struct Beam {
    Vector3 origin;
    Vector3 direction;  // world frame, unit length
    int ring;
    std::uint32_t id;    // column * rings + ring
    std::uint64_t seed;  // of this beam's random stream
  };
  enum class HitKind : std::uint8_t { none, absorbed, floor, ceiling, primitive };
  struct Hit {
    double t;
    HitKind kind = HitKind::none;
    const Primitive* primitive = nullptr;
  };
  struct Span {  // a candidate and the (unwrapped) columns it covers
    Candidate candidate;
    std::int32_t first_column;
    std::int32_t last_column;
  };
  // Per-column candidate lists in one array (compressed sparse rows).
  struct Bins {
    std::vector<std::uint32_t> begin;  // columns + 1 offsets
    std::vector<Candidate> entries;
  };

  void bin(std::span<const Primitive> primitives, const Pose& pose, bool nearest_first,
           Bins& bins);
  bool static_bins_valid(const SceneView& scene, const Pose& pose) const;

  Hit hit_floor_or_ceiling(const SceneView& scene, const Beam& beam) const;
  // Also counts, per owner, the beams that would reach it if nothing else were in the way.
  void hit_dynamic(const SceneView& scene, const Beam& beam, const Candidate* begin,
                   const Candidate* end, std::vector<OwnerStats>& stats, Hit& hit);
  void hit_static(const SceneView& scene, const Beam& beam, const Candidate* begin,
                  const Candidate* end, Hit& hit) const;
  void emit(const SceneView& scene, const Beam& beam, const Hit& hit, int column, float time,
            Frame& out, std::vector<OwnerStats>& stats) const;

  SensorModel sensor_;
  std::vector<double> ring_sin_;
  std::vector<double> ring_cos_;
  std::vector<double> ring_elevation_;
  std::vector<double> column_cos_;  // sensor-frame azimuth of each column
  std::vector<double> column_sin_;

  Bins static_bins_;
  Bins dynamic_bins_;
  std::vector<Span> spans_;
  std::vector<std::uint32_t> fill_;
  std::vector<std::uint32_t> last_ray_of_owner_;

  const Primitive* binned_statics_ = nullptr;
  std::size_t binned_static_count_ = 0;
  Pose binned_pose_;
  bool has_static_bins_ = false;
};

}  // namespace pnlidar::sim::detail
