#pragma once

// The text header of a PCD file, checked line by line before PCL reads the data, so that
// a malformed file gets a message naming the file and the line (PCL's own reader only
// says that it failed).

#include <array>
#include <cstdint>
#include <istream>
#include <string_view>
#include <string>
#include <vector>

namespace pnlidar::pcd {

// The entries of a PCD header other than VERSION (COLUMNS is PCL's old name of FIELDS). PCL
// reads any line that starts with one of them as a header line, even after DATA.
inline constexpr std::array<std::string_view, 10> kPcdHeaderEntries = {
    "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

struct PcdField {
  std::string name;
  int size = 4;     // bytes per element
  char type = 'F';  // F float, I signed, U unsigned
  int count = 1;    // elements
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  std::string data;  // ascii, binary or binary_compressed
  int data_line = 0;

  const PcdField* find(const std::string& name) const;
};

// Reads the header up to and including the DATA line. Throws std::runtime_error
// "<file>:<line>: <problem>" on anything PCL would refuse or misread, and when x, y or z
// is missing.
PcdHeader parse_pcd_header(std::istream& in, const std::string& file);

}  // namespace pnlidar::pcd
