#pragma once

// Test-only: the fields of a binary PCD file as doubles, by name.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pnlidar::velodyne::testing {

struct PcdCloud {
  std::size_t points = 0;
  std::map<std::string, std::vector<double>> fields;
};

// Throws std::runtime_error naming the file when it is not a binary PCD.
PcdCloud read_binary_pcd(const std::filesystem::path& file);

}  // namespace pnlidar::velodyne::testing
