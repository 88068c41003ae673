#pragma once

// L-CAS label files (cloud_annotation_tool): one object per line,
//   class cx cy cz minx miny minz maxx maxy maxz visibility
// centroid and axis-aligned box in the sensor frame, visibility 0 (visible) or 1 (partly).

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::pcd {

struct LcasLabel {
  std::string cls;
  std::array<float, 3> centroid{0, 0, 0};
  std::array<float, 3> min{0, 0, 0};
  std::array<float, 3> max{0, 0, 0};
  int visibility = 0;
};

// Parses a whole file's text; `file` names it in errors ("<file>:<line>: ..."). Blank lines
// and lines starting with '#' are skipped; "dontcare" lines (the tool's way of removing a
// label) too.
std::vector<LcasLabel> parse_lcas_labels(std::string_view text, const std::string& file);
std::vector<LcasLabel> read_lcas_labels(const std::filesystem::path& file);

// One line without its newline, numbers with 6 significant digits as the annotation tool
// wrote them (boost::to_string): "pedestrian 16.8915 0.282575 0.0424143 ... 0".
std::string format_lcas_label(const LcasLabel& label);

}  // namespace pnlidar::pcd
