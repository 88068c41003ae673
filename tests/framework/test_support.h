#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "pnlidar/diagnostics.h"

namespace pnlidar::test {

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(PNLIDAR_FIXTURE_DIR) / name;
}

// A fresh, empty folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    auto base = std::filesystem::temp_directory_path();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = base / ("pnlidar-test-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                    std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

// Whether any diagnostic's full text contains `needle`.
inline bool mentions(const Diagnostics& d, const std::string& needle) {
  for (const auto& item : d.items())
    if (item.str().find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace pnlidar::test
