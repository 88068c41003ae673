#pragma once

// Helpers for the PCD tests: a scratch folder removed afterwards, and small files in it.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar::pcd::testing {

using pnlidar::testing::ScratchDir;
using pnlidar::testing::read_text;

// An ascii PCD header for `fields` (space-separated names, all F 4 unless given).
inline std::string ascii_header(const std::string& fields, const std::string& sizes, const std::string& types,
                                std::size_t points) {
  std::string counts;
  for (char c : sizes)
    if (c != ' ') counts += counts.empty() ? "1" : " 1";
  const std::string n = std::to_string(points);
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " +
         counts + "\nWIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA ascii\n";
}

}  // namespace pnlidar::pcd::testing
