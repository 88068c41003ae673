#pragma once

// Frame files and what their names say: L-CAS names PCDs by timestamp
// ("1464001237.670017000.pcd"), ROS 2 tools by nanoseconds ("1673400472138016708.pcd"),
// KITTI-style layouts (and sinks.pcd by default) by frame number ("000042.pcd").

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::pcd {

struct FrameName {
  bool has_stamp = false;
  double stamp = 0;  // seconds
  bool has_sequence = false;
  std::uint64_t sequence = 0;
};

// "1464001237.670017000": a decimal number, the stamp in seconds.
// "1673400472138016708": 10 or more digits, an epoch time whose first 10 digits are seconds
//                        (so milli-, micro- and nanosecond names all work).
// "000042": up to 9 digits, a frame number.
// Anything else says nothing.
FrameName parse_frame_name(std::string_view stem);

// `path` itself when it is a file; else the folder's *.pcd files (not recursive), those
// whose names are numbers first in numeric order, then the others by name. Throws
// std::runtime_error when the path does not exist or holds no PCD file.
std::vector<std::filesystem::path> list_pcd_files(const std::filesystem::path& path);

// Base names for a sink: "000042", and for stamps the shortest decimal that reads back as
// the same double, with at least 9 decimals ("1464001237.670017000").
std::string sequence_file_name(std::uint64_t sequence);
std::string stamp_file_name(double stamp);

}  // namespace pnlidar::pcd
