#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "pnlidar/sim/types.hpp"

namespace pnlidar::sim::detail {

using Vector3 = Eigen::Vector3d;

// What a beam learns from the surface it hits, and whom the point belongs to.
struct Surface {
  float reflectivity = 0.5f;
  float transmission = 0.0f;  // probability that a beam passes through
  float grazing_cos = 0.0f;   // |cos(incidence)| below this: no return (specular glass)
  PointClass point_class = PointClass::background;
  std::uint16_t static_object = 0;  // 1-based; 0 for dynamic objects
  std::int32_t owner = -1;          // dynamic object index; -1 for the static scene
};

enum class Shape : std::uint8_t { box, cylinder, sphere, ellipsoid, capsule };

// A closed solid. Boxes and ellipsoids turn about the vertical axis only, cylinders stand
// upright, capsules point anywhere. Build them with the factories below.
struct Primitive {
  Shape shape = Shape::sphere;
  Vector3 p0 = Vector3::Zero();  // centre; capsule: first end of the axis
  Vector3 p1 = Vector3::Zero();  // box: half sizes; ellipsoid: semi-axes; capsule: second end;
                                 // cylinder: (0, 0, half height)
  double radius = 0.0;           // cylinder, sphere, capsule
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  Surface surface;
};

Primitive make_box(const Vector3& centre, const Vector3& half_size, double yaw,
                   const Surface& surface);
// Upright cylinder standing on z = base_z.
Primitive make_cylinder(double x, double y, double base_z, double height, double radius,
                        const Surface& surface);
Primitive make_sphere(const Vector3& centre, double radius, const Surface& surface);
Primitive make_ellipsoid(const Vector3& centre, const Vector3& semi_axes, double yaw,
                         const Surface& surface);
Primitive make_capsule(const Vector3& end_a, const Vector3& end_b, double radius,
                       const Surface& surface);

// Nearest t in (t_min, t_max) at which origin + t * direction meets the solid's surface.
// `direction` must have unit length.
bool intersect(const Primitive& primitive, const Vector3& origin, const Vector3& direction,
               double t_min, double t_max, double& t);

// Outward unit normal at a point on (or very near) the surface.
Vector3 surface_normal(const Primitive& primitive, const Vector3& point);

struct Aabb {
  Vector3 min;
  Vector3 max;
};

// Axis-aligned bounds in a frame with origin `origin` turned by `yaw` (world frame: zero, 0).
Aabb bounding_box(const Primitive& primitive, const Vector3& origin, double cos_yaw,
                  double sin_yaw);
inline Aabb world_bounding_box(const Primitive& primitive) {
  return bounding_box(primitive, Vector3::Zero(), 1.0, 0.0);
}

// How a solid looks from a viewpoint, horizontally: used to bin it by azimuth column.
struct HorizontalExtent {
  bool surrounds_viewpoint = false;  // the viewpoint is inside the footprint: every azimuth
  double azimuth_centre = 0.0;       // radians, world frame
  double azimuth_below = 0.0;        // the solid spans [centre - below, centre + above]
  double azimuth_above = 0.0;
  double nearest = 0.0;   // horizontal distance to the nearest point of the footprint
  double farthest = 0.0;  // ... and to the farthest
};
HorizontalExtent horizontal_extent(const Primitive& primitive, double view_x, double view_y);

// Horizontal distance from a point to the solid's footprint (0 inside).
double footprint_distance(const Primitive& primitive, double x, double y);

}  // namespace pnlidar::sim::detail
