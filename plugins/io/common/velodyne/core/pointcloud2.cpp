// sensor_msgs/PointCloud2 to points: fields found by name, read by datatype and offset.

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pnlidar/velodyne/ros1_messages.hpp"

namespace pnlidar::velodyne::ros1 {

namespace {

std::size_t datatype_size(std::uint8_t t) {
  switch (t) {
    case 1: case 2: return 1;
    case 3: case 4: return 2;
    case 5: case 6: case 7: return 4;
    case 8: return 8;
    default: return 0;
  }
}

// One field's place in a point, or absent.
struct FieldReader {
  bool present = false;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  bool swap = false;

  double read(const std::uint8_t* point) const {
    std::uint8_t raw[8];
    const std::size_t n = datatype_size(datatype);
    std::memcpy(raw, point + offset, n);
    if (swap) std::reverse(raw, raw + n);
    switch (datatype) {
      case 1: { std::int8_t v; std::memcpy(&v, raw, 1); return v; }
      case 2: return raw[0];
      case 3: { std::int16_t v; std::memcpy(&v, raw, 2); return v; }
      case 4: { std::uint16_t v; std::memcpy(&v, raw, 2); return v; }
      case 5: { std::int32_t v; std::memcpy(&v, raw, 4); return v; }
      case 6: { std::uint32_t v; std::memcpy(&v, raw, 4); return v; }
      case 7: { float v; std::memcpy(&v, raw, 4); return v; }
      default: { double v; std::memcpy(&v, raw, 8); return v; }
    }
  }
};

FieldReader find_field(const PointCloud2& c, std::initializer_list<const char*> names, bool required) {
  for (const char* name : names) {
    for (const PointField& f : c.fields) {
      if (f.name != name) continue;
      const std::size_t size = datatype_size(f.datatype);
      if (size == 0)
        throw MessageError("PointCloud2 field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
      if (f.offset + size > c.point_step)
        throw MessageError("PointCloud2 field '" + f.name + "' at offset " + std::to_string(f.offset) +
                           " does not fit in point_step " + std::to_string(c.point_step));
      return {true, f.offset, f.datatype, c.is_bigendian};
    }
  }
  if (required) throw MessageError(std::string("PointCloud2 has no field '") + *names.begin() + "'");
  return {};
}

}  // namespace

CloudConversion convert_point_cloud2(const PointCloud2& c, double min_range_m, double max_range_m,
                                     std::vector<VelodynePoint>& out) {
  const FieldReader x = find_field(c, {"x"}, true), y = find_field(c, {"y"}, true), z = find_field(c, {"z"}, true);
  const FieldReader intensity = find_field(c, {"intensity", "reflectivity", "i"}, false);
  const FieldReader ring = find_field(c, {"ring", "channel"}, false);
  const FieldReader time = find_field(c, {"time", "t"}, false);
  CloudConversion result;
  result.has_intensity = intensity.present;
  result.has_ring = ring.present;
  result.has_time = time.present;
  // Ouster's "t" is unsigned nanoseconds; velodyne_pointcloud's "time" is float seconds.
  const double time_scale = time.present && time.datatype == 6 ? 1e-9 : 1.0;
  const double min2 = min_range_m * min_range_m, max2 = max_range_m * max_range_m;
  // A cloud of no points, whatever its row count says (2^32 empty rows took 11 s, found by fuzzing).
  if (c.width == 0 || c.height == 0) return result;
  out.reserve(out.size() + std::size_t(c.width) * c.height);
  for (std::uint32_t row = 0; row < c.height; ++row) {
    const std::uint8_t* p = c.data.data() + std::size_t(row) * c.row_step;
    for (std::uint32_t i = 0; i < c.width; ++i, p += c.point_step) {
      const double px = x.read(p), py = y.read(p), pz = z.read(p);
      if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) {
        ++result.skipped_invalid;
        continue;
      }
      const double r2 = px * px + py * py + pz * pz;
      if (r2 < min2 || r2 > max2) {
        ++result.skipped_range;
        continue;
      }
      VelodynePoint v{};
      v.x = float(px);
      v.y = float(py);
      v.z = float(pz);
      v.intensity = intensity.present ? float(intensity.read(p)) : 0.0f;
      v.time = time.present ? float(time.read(p) * time_scale) : 0.0f;
      if (ring.present) {
        // A ring that is no ring number (negative, NaN, beyond 16 bits: a corrupt message)
        // makes the point as unusable as a NaN coordinate, and has no uint16 value.
        const double r = ring.read(p);
        if (!(r >= 0.0 && r <= 65535.0)) {
          ++result.skipped_invalid;
          continue;
        }
        v.ring = std::uint16_t(r);
      }
      out.push_back(v);
    }
  }
  return result;
}

}  // namespace pnlidar::velodyne::ros1
