#pragma once

// Per-laser corrections of a Velodyne sensor, in the model of velodyne_pointcloud's
// calibration YAML: the elevation of each laser, its azimuth offset, a distance offset and
// the small vertical and horizontal offsets of its optical centre.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/velodyne/packet.hpp"

namespace pnlidar::velodyne {

struct LaserCorrection {
  double elevation_deg = 0;       // vert_correction
  double azimuth_offset_deg = 0;  // rot_correction: the beam points at (azimuth - offset)
  double distance_offset_m = 0;   // dist_correction, added to every non-zero distance
  double vertical_offset_m = 0;   // vert_offset_correction
  double horizontal_offset_m = 0; // horiz_offset_correction
};

struct Calibration {
  std::string source;                  // "built-in VLP-16 table" or the file it came from
  double distance_resolution_m = 0.002;
  std::vector<LaserCorrection> lasers;  // indexed by the laser's channel in the packet
  // lasers[i]'s rank by elevation, 0 = lowest (ties keep the channel order).
  std::vector<std::uint16_t> ring;

  std::size_t size() const { return lasers.size(); }
};

// Fills `ring` from the elevations.
void assign_rings(Calibration& c);

// The tables of the VLP-16 and VLP-32C user manuals (there is no velodyne calibration
// package in Debian). VLP-16: 2 mm distance units, elevations -15..+15 in 2 degree steps in
// the firing order -15, 1, -13, 3, ...; VLP-32C: 4 mm units, its 32 elevations (-25..+15)
// and the azimuth offsets of +-1.4 and +-4.2 degrees.
Calibration builtin_calibration(Model m);

// The model a calibration belongs to, from its laser count.
Model model_of(const Calibration& c);

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a velodyne_pointcloud-style calibration YAML (num_lasers, distance_resolution,
// lasers: [{laser_id, rot_correction, vert_correction (radians), dist_correction, ...}]).
// Throws CalibrationError naming the file and the offending laser.
Calibration load_calibration_yaml(const std::filesystem::path& file);
Calibration parse_calibration_yaml(const std::string& text, const std::string& source);

}  // namespace pnlidar::velodyne
