// velodyne_pointcloud's calibration YAML (angles in radians, distances in metres).

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "pnlidar/velodyne/calibration.hpp"

namespace pnlidar::velodyne {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

double number(const YAML::Node& laser, const char* key, double fallback) {
  YAML::Node v = laser[key];
  return v ? v.as<double>() : fallback;
}

}  // namespace

Calibration parse_calibration_yaml(const std::string& text, const std::string& source) {
  auto fail = [&](const std::string& what) -> CalibrationError {
    return CalibrationError(source + ": " + what);
  };
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw fail(std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["lasers"] || !root["lasers"].IsSequence())
    throw fail("no 'lasers' list: not a velodyne_pointcloud calibration file");
  const YAML::Node lasers = root["lasers"];
  Calibration c;
  c.source = source;
  try {
    c.distance_resolution_m = root["distance_resolution"] ? root["distance_resolution"].as<double>() : 0.002;
    std::size_t count = root["num_lasers"] ? root["num_lasers"].as<std::size_t>() : lasers.size();
    if (count != 16 && count != 32)
      throw fail("num_lasers is " + std::to_string(count) + "; only 16 (VLP-16) and 32 (VLP-32C) are read");
    if (lasers.size() != count)
      throw fail("num_lasers is " + std::to_string(count) + " but 'lasers' has " +
                 std::to_string(lasers.size()) + " entries");
    if (!(c.distance_resolution_m > 0 && c.distance_resolution_m < 0.1))
      throw fail("distance_resolution must be in (0, 0.1) m");
    c.lasers.resize(count);
    std::set<std::size_t> seen;
    for (std::size_t i = 0; i < lasers.size(); ++i) {
      const YAML::Node l = lasers[i];
      std::string where = "laser entry " + std::to_string(i);
      if (!l["laser_id"] || !l["vert_correction"])
        throw fail(where + " lacks laser_id or vert_correction");
      std::size_t id = l["laser_id"].as<std::size_t>();
      if (id >= count || !seen.insert(id).second)
        throw fail(where + ": laser_id " + std::to_string(id) + " is out of range or repeated");
      LaserCorrection& lc = c.lasers[id];
      lc.elevation_deg = l["vert_correction"].as<double>() * kDegPerRad;
      lc.azimuth_offset_deg = number(l, "rot_correction", 0) * kDegPerRad;
      lc.distance_offset_m = number(l, "dist_correction", 0);
      lc.vertical_offset_m = number(l, "vert_offset_correction", 0);
      lc.horizontal_offset_m = number(l, "horiz_offset_correction", 0);
      // Two-point distance and focal intensity corrections exist for the HDL-64 only.
      for (const char* key : {"dist_correction_x", "dist_correction_y"}) {
        double v = number(l, key, 0);
        if (v != 0 && v != lc.distance_offset_m)
          throw fail(where + ": " + key + " (HDL-64 two-point correction) is not supported");
      }
      if (number(l, "focal_slope", 0) != 0)
        throw fail(where + ": focal_slope (HDL-64 intensity correction) is not supported");
      if (std::abs(lc.elevation_deg) > 45 || std::abs(lc.azimuth_offset_deg) > 45)
        throw fail(where + ": angles must be in radians (|angle| <= 45 degrees)");
    }
  } catch (const YAML::Exception& e) {
    throw fail(std::string("bad value: ") + e.what());
  }
  assign_rings(c);
  return c;
}

Calibration load_calibration_yaml(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CalibrationError(file.string() + ": cannot open the calibration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_calibration_yaml(text.str(), file.string());
}

}  // namespace pnlidar::velodyne
