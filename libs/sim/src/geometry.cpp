#include "geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pnlidar::sim::detail {
namespace {

constexpr double kParallel = 1e-12;

// Into the primitive's yawed frame (rotation only).
inline void to_local(const Primitive& p, double x, double y, double& lx, double& ly) {
  lx = p.cos_yaw * x + p.sin_yaw * y;
  ly = -p.sin_yaw * x + p.cos_yaw * y;
}

inline Vector3 from_local(const Primitive& p, const Vector3& v) {
  return {p.cos_yaw * v.x() - p.sin_yaw * v.y(), p.sin_yaw * v.x() + p.cos_yaw * v.y(), v.z()};
}

inline bool accept(double t, double t_min, double t_max, double& best) {
  if (t > t_min && t < t_max && t < best) {
    best = t;
    return true;
  }
  return false;
}

bool intersect_box(const Primitive& p, const Vector3& o, const Vector3& d, double t_min,
                   double t_max, double& t) {
  double origin[3];
  double dir[3];
  to_local(p, o.x() - p.p0.x(), o.y() - p.p0.y(), origin[0], origin[1]);
  origin[2] = o.z() - p.p0.z();
  to_local(p, d.x(), d.y(), dir[0], dir[1]);
  dir[2] = d.z();
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double half = p.p1[axis];
    if (std::abs(dir[axis]) < kParallel) {
      if (std::abs(origin[axis]) > half) return false;
      continue;
    }
    const double inverse = 1.0 / dir[axis];
    double t0 = (-half - origin[axis]) * inverse;
    double t1 = (half - origin[axis]) * inverse;
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return false;
  }
  // From inside (a sensor within a trolley, say) the beam meets the far side.
  const double hit = t_near > t_min ? t_near : t_far;
  if (hit <= t_min || hit >= t_max) return false;
  t = hit;
  return true;
}

bool intersect_cylinder(const Primitive& p, const Vector3& o, const Vector3& d, double t_min,
                        double t_max, double& t) {
  const double ox = o.x() - p.p0.x();
  const double oy = o.y() - p.p0.y();
  const double oz = o.z() - p.p0.z();
  const double half_height = p.p1.z();
  const double r2 = p.radius * p.radius;
  double best = std::numeric_limits<double>::infinity();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > kParallel) {
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;  // the infinite cylinder is missed, so are its caps
    const double root = std::sqrt(disc);
    for (double candidate : {(-b - root) / a, (-b + root) / a}) {
      if (std::abs(oz + candidate * d.z()) <= half_height &&
          accept(candidate, t_min, t_max, best)) {
        break;
      }
    }
  }
  if (std::abs(d.z()) > kParallel) {
    for (double cap : {half_height, -half_height}) {
      const double candidate = (cap - oz) / d.z();
      const double x = ox + candidate * d.x();
      const double y = oy + candidate * d.y();
      if (x * x + y * y <= r2) accept(candidate, t_min, t_max, best);
    }
  }
  if (best == std::numeric_limits<double>::infinity()) return false;
  t = best;
  return true;
}

// Ray against the unit sphere after the caller's change of variables; `d` need not be unit.
bool intersect_unit_sphere(const Vector3& o, const Vector3& d, double t_min, double t_max,
                           double& t) {
  const double a = d.squaredNorm();
  const double b = o.dot(d);
  const double c = o.squaredNorm() - 1.0;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  double best = std::numeric_limits<double>::infinity();
  if (!accept((-b - root) / a, t_min, t_max, best)) accept((-b + root) / a, t_min, t_max, best);
  if (best == std::numeric_limits<double>::infinity()) return false;
  t = best;
  return true;
}

bool intersect_sphere(const Primitive& p, const Vector3& o, const Vector3& d, double t_min,
                      double t_max, double& t) {
  const double inverse = 1.0 / p.radius;
  return intersect_unit_sphere((o - p.p0) * inverse, d * inverse, t_min, t_max, t);
}

bool intersect_ellipsoid(const Primitive& p, const Vector3& o, const Vector3& d, double t_min,
                         double t_max, double& t) {
  Vector3 origin;
  Vector3 dir;
  to_local(p, o.x() - p.p0.x(), o.y() - p.p0.y(), origin.x(), origin.y());
  origin.z() = o.z() - p.p0.z();
  to_local(p, d.x(), d.y(), dir.x(), dir.y());
  dir.z() = d.z();
  // Scaling each axis turns the ellipsoid into the unit sphere and keeps t unchanged.
  const Vector3 inverse_axes = p.p1.cwiseInverse();
  return intersect_unit_sphere(origin.cwiseProduct(inverse_axes), dir.cwiseProduct(inverse_axes),
                               t_min, t_max, t);
}

bool intersect_sphere_at(const Vector3& centre, double radius, const Vector3& o,
                         const Vector3& d, double t_min, double t_max, double& best) {
  const Vector3 oc = o - centre;
  const double b = oc.dot(d);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  return accept(-b - root, t_min, t_max, best) || accept(-b + root, t_min, t_max, best);
}

// Cylinder body plus hemispherical ends (after I. Quilez's capsule intersector).
bool intersect_capsule(const Primitive& p, const Vector3& o, const Vector3& d, double t_min,
                       double t_max, double& t) {
  const Vector3 axis = p.p1 - p.p0;
  const Vector3 oa = o - p.p0;
  const double axis2 = axis.squaredNorm();
  const double axis_d = axis.dot(d);
  const double axis_oa = axis.dot(oa);
  const double d_oa = d.dot(oa);
  const double a = axis2 - axis_d * axis_d;
  double best = std::numeric_limits<double>::infinity();
  if (a > kParallel * axis2) {
    const double b = axis2 * d_oa - axis_oa * axis_d;
    const double c = axis2 * oa.squaredNorm() - axis_oa * axis_oa - p.radius * p.radius * axis2;
    const double h = b * b - a * c;
    if (h < 0.0) return false;  // misses the infinite cylinder, hence the end spheres too
    const double candidate = (-b - std::sqrt(h)) / a;
    const double along = axis_oa + candidate * axis_d;
    if (along > 0.0 && along < axis2 && accept(candidate, t_min, t_max, best)) {
      t = best;
      return true;
    }
  }
  intersect_sphere_at(p.p0, p.radius, o, d, t_min, t_max, best);
  intersect_sphere_at(p.p1, p.radius, o, d, t_min, t_max, best);
  if (best == std::numeric_limits<double>::infinity()) return false;
  t = best;
  return true;
}

double wrap_angle(double angle) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  angle = std::fmod(angle, two_pi);
  if (angle > std::numbers::pi) angle -= two_pi;
  if (angle <= -std::numbers::pi) angle += two_pi;
  return angle;
}

// Circle that contains the footprint of a round solid.
void footprint_circle(const Primitive& p, double& cx, double& cy, double& radius) {
  switch (p.shape) {
    case Shape::capsule: {
      cx = 0.5 * (p.p0.x() + p.p1.x());
      cy = 0.5 * (p.p0.y() + p.p1.y());
      radius = 0.5 * std::hypot(p.p1.x() - p.p0.x(), p.p1.y() - p.p0.y()) + p.radius;
      return;
    }
    case Shape::ellipsoid:
      cx = p.p0.x();
      cy = p.p0.y();
      radius = std::max(p.p1.x(), p.p1.y());
      return;
    default:
      cx = p.p0.x();
      cy = p.p0.y();
      radius = p.radius;
      return;
  }
}

}  // namespace

Primitive make_box(const Vector3& centre, const Vector3& half_size, double yaw,
                   const Surface& surface) {
  Primitive p;
  p.shape = Shape::box;
  p.p0 = centre;
  p.p1 = half_size;
  p.cos_yaw = std::cos(yaw);
  p.sin_yaw = std::sin(yaw);
  p.surface = surface;
  return p;
}

Primitive make_cylinder(double x, double y, double base_z, double height, double radius,
                        const Surface& surface) {
  Primitive p;
  p.shape = Shape::cylinder;
  p.p0 = {x, y, base_z + 0.5 * height};
  p.p1 = {0.0, 0.0, 0.5 * height};
  p.radius = radius;
  p.surface = surface;
  return p;
}

Primitive make_sphere(const Vector3& centre, double radius, const Surface& surface) {
  Primitive p;
  p.shape = Shape::sphere;
  p.p0 = centre;
  p.radius = radius;
  p.surface = surface;
  return p;
}

Primitive make_ellipsoid(const Vector3& centre, const Vector3& semi_axes, double yaw,
                         const Surface& surface) {
  Primitive p = make_box(centre, semi_axes, yaw, surface);
  p.shape = Shape::ellipsoid;
  return p;
}

Primitive make_capsule(const Vector3& end_a, const Vector3& end_b, double radius,
                       const Surface& surface) {
  Primitive p;
  p.shape = Shape::capsule;
  p.p0 = end_a;
  p.p1 = end_b;
  p.radius = radius;
  p.surface = surface;
  return p;
}

bool intersect(const Primitive& primitive, const Vector3& origin, const Vector3& direction,
               double t_min, double t_max, double& t) {
  switch (primitive.shape) {
    case Shape::box: return intersect_box(primitive, origin, direction, t_min, t_max, t);
    case Shape::cylinder:
      return intersect_cylinder(primitive, origin, direction, t_min, t_max, t);
    case Shape::sphere: return intersect_sphere(primitive, origin, direction, t_min, t_max, t);
    case Shape::ellipsoid:
      return intersect_ellipsoid(primitive, origin, direction, t_min, t_max, t);
    case Shape::capsule:
      return intersect_capsule(primitive, origin, direction, t_min, t_max, t);
  }
  return false;
}

Vector3 surface_normal(const Primitive& p, const Vector3& point) {
  switch (p.shape) {
    case Shape::box: {
      double local[3];
      to_local(p, point.x() - p.p0.x(), point.y() - p.p0.y(), local[0], local[1]);
      local[2] = point.z() - p.p0.z();
      int face = 0;
      double best = -1.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double ratio = std::abs(local[axis]) / p.p1[axis];
        if (ratio > best) {
          best = ratio;
          face = axis;
        }
      }
      Vector3 normal = Vector3::Zero();
      normal[face] = local[face] >= 0.0 ? 1.0 : -1.0;
      return from_local(p, normal);
    }
    case Shape::cylinder: {
      const double dx = point.x() - p.p0.x();
      const double dy = point.y() - p.p0.y();
      const double dz = point.z() - p.p0.z();
      const double radial = std::sqrt(dx * dx + dy * dy);  // not hypot: runs per point, and slow
      if (p.p1.z() - std::abs(dz) < p.radius - radial || radial < 1e-12) {
        return {0.0, 0.0, dz >= 0.0 ? 1.0 : -1.0};
      }
      return {dx / radial, dy / radial, 0.0};
    }
    case Shape::sphere: return (point - p.p0).normalized();
    case Shape::ellipsoid: {
      Vector3 local;
      to_local(p, point.x() - p.p0.x(), point.y() - p.p0.y(), local.x(), local.y());
      local.z() = point.z() - p.p0.z();
      const Vector3 gradient = local.cwiseQuotient(p.p1.cwiseProduct(p.p1));
      return from_local(p, gradient).normalized();
    }
    case Shape::capsule: {
      const Vector3 axis = p.p1 - p.p0;
      const double s = std::clamp((point - p.p0).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
      return (point - (p.p0 + s * axis)).normalized();
    }
  }
  return Vector3::UnitZ();
}

Aabb bounding_box(const Primitive& p, const Vector3& origin, double cos_yaw, double sin_yaw) {
  auto to_frame = [&](const Vector3& v) {
    const Vector3 r = v - origin;
    return Vector3{cos_yaw * r.x() + sin_yaw * r.y(), -sin_yaw * r.x() + cos_yaw * r.y(), r.z()};
  };
  const double cos_rel = p.cos_yaw * cos_yaw + p.sin_yaw * sin_yaw;
  const double sin_rel = p.sin_yaw * cos_yaw - p.cos_yaw * sin_yaw;
  switch (p.shape) {
    case Shape::box: {
      const Vector3 c = to_frame(p.p0);
      const Vector3 half{std::abs(cos_rel) * p.p1.x() + std::abs(sin_rel) * p.p1.y(),
                         std::abs(sin_rel) * p.p1.x() + std::abs(cos_rel) * p.p1.y(), p.p1.z()};
      return {c - half, c + half};
    }
    case Shape::ellipsoid: {
      const Vector3 c = to_frame(p.p0);
      const double a = p.p1.x();
      const double b = p.p1.y();
      const Vector3 half{std::hypot(a * cos_rel, b * sin_rel), std::hypot(a * sin_rel, b * cos_rel),
                         p.p1.z()};
      return {c - half, c + half};
    }
    case Shape::cylinder: {
      const Vector3 c = to_frame(p.p0);
      const Vector3 half{p.radius, p.radius, p.p1.z()};
      return {c - half, c + half};
    }
    case Shape::sphere: {
      const Vector3 c = to_frame(p.p0);
      const Vector3 half = Vector3::Constant(p.radius);
      return {c - half, c + half};
    }
    case Shape::capsule: {
      const Vector3 a = to_frame(p.p0);
      const Vector3 b = to_frame(p.p1);
      const Vector3 half = Vector3::Constant(p.radius);
      return {a.cwiseMin(b) - half, a.cwiseMax(b) + half};
    }
  }
  return {origin, origin};
}

HorizontalExtent horizontal_extent(const Primitive& p, double view_x, double view_y) {
  HorizontalExtent extent;
  if (p.shape == Shape::box) {
    double lx = 0.0;
    double ly = 0.0;
    to_local(p, view_x - p.p0.x(), view_y - p.p0.y(), lx, ly);
    const double hx = p.p1.x();
    const double hy = p.p1.y();
    extent.azimuth_centre = std::atan2(p.p0.y() - view_y, p.p0.x() - view_x);
    double lowest = 0.0;
    double highest = 0.0;
    for (int corner = 0; corner < 4; ++corner) {
      const double cx = (corner & 1) ? hx : -hx;
      const double cy = (corner & 2) ? hy : -hy;
      const double wx = p.p0.x() + p.cos_yaw * cx - p.sin_yaw * cy - view_x;
      const double wy = p.p0.y() + p.sin_yaw * cx + p.cos_yaw * cy - view_y;
      extent.farthest = std::max(extent.farthest, std::hypot(wx, wy));
      const double offset = wrap_angle(std::atan2(wy, wx) - extent.azimuth_centre);
      lowest = std::min(lowest, offset);
      highest = std::max(highest, offset);
    }
    const double gap_x = std::max(std::abs(lx) - hx, 0.0);
    const double gap_y = std::max(std::abs(ly) - hy, 0.0);
    extent.nearest = std::hypot(gap_x, gap_y);
    extent.surrounds_viewpoint = extent.nearest == 0.0;
    extent.azimuth_below = -lowest;
    extent.azimuth_above = highest;
    return extent;
  }
  double cx = 0.0;
  double cy = 0.0;
  double radius = 0.0;
  footprint_circle(p, cx, cy, radius);
  const double distance = std::hypot(cx - view_x, cy - view_y);
  extent.farthest = distance + radius;
  if (distance <= radius * 1.000001) {
    extent.surrounds_viewpoint = true;
    return extent;
  }
  extent.azimuth_centre = std::atan2(cy - view_y, cx - view_x);
  extent.azimuth_below = extent.azimuth_above = std::asin(radius / distance);
  extent.nearest = distance - radius;
  return extent;
}

double footprint_distance(const Primitive& p, double x, double y) {
  switch (p.shape) {
    case Shape::box: {
      double lx = 0.0;
      double ly = 0.0;
      to_local(p, x - p.p0.x(), y - p.p0.y(), lx, ly);
      return std::hypot(std::max(std::abs(lx) - p.p1.x(), 0.0),
                        std::max(std::abs(ly) - p.p1.y(), 0.0));
    }
    case Shape::capsule: {
      const double ax = p.p1.x() - p.p0.x();
      const double ay = p.p1.y() - p.p0.y();
      const double length2 = ax * ax + ay * ay;
      const double s =
          length2 > 0.0 ? std::clamp(((x - p.p0.x()) * ax + (y - p.p0.y()) * ay) / length2, 0.0, 1.0)
                        : 0.0;
      return std::max(std::hypot(x - p.p0.x() - s * ax, y - p.p0.y() - s * ay) - p.radius, 0.0);
    }
    default: {
      double cx = 0.0;
      double cy = 0.0;
      double radius = 0.0;
      footprint_circle(p, cx, cy, radius);
      return std::max(std::hypot(x - cx, y - cy) - radius, 0.0);
    }
  }
}

}  // namespace pnlidar::sim::detail
