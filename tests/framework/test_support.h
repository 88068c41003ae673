#pragma once

#include <unistd.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "pnlidar/diagnostics.h"
#include "pnlidar/testing/scratch_dir.h"

namespace pnlidar::test {

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(PNLIDAR_FIXTURE_DIR) / name;
}

using TempDir = pnlidar::testing::ScratchDir;

// Runs a shell command; its exit code and what it printed (stdout and stderr together).
struct CommandResult {
  int code = -1;
  std::string out;
};
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Whether any diagnostic's full text contains `needle`.
inline bool mentions(const Diagnostics& d, const std::string& needle) {
  for (const auto& item : d.items())
    if (item.str().find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace pnlidar::test
