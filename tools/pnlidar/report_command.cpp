// pnlidar report: the tables and plots of a sweep, made by tools/sweep_report.py.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "commands.h"

namespace pnlidar::cli {

namespace fs = std::filesystem;

namespace {

// Installed: <prefix>/bin/pnlidar and <prefix>/share/pnlidar/tools; else the source tree's tools/.
fs::path report_script() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/pnlidar/tools/sweep_report.py";
    if (fs::exists(installed, ec)) return installed;
  }
  return fs::path(PNLIDAR_SOURCE_TOOLS_DIR) / "sweep_report.py";
}

// PNLIDAR_PYTHON, else the system's python3 (Debian's, which has python3-matplotlib), else PATH's.
std::string python() {
  if (const char* p = std::getenv("PNLIDAR_PYTHON"); p && *p) return p;
  std::error_code ec;
  return fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
}

}  // namespace

int report_sweep(const ReportOptions& o) {
  std::error_code ec;
  if (!fs::exists(o.sweep_dir / "sweep.json", ec)) {
    std::fprintf(stderr, "%s: not a sweep folder (no sweep.json); give the --output of `pnlidar sweep`\n",
                 o.sweep_dir.string().c_str());
    return kExitConfig;
  }
  const fs::path script = report_script();
  if (!fs::exists(script, ec)) {
    std::fprintf(stderr, "pnlidar report: %s is missing from this installation\n", script.string().c_str());
    return kExitRuntime;
  }
  std::vector<std::string> args = {python(), script.string(), o.sweep_dir.string()};
  if (!o.output.empty()) args.insert(args.end(), {"--output", o.output.string()});
  if (o.no_plots) args.push_back("--no-plots");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  ::execvp(argv[0], argv.data());
  std::fprintf(stderr, "pnlidar report: cannot run %s: %s\n", argv[0], std::strerror(errno));
  return kExitRuntime;
}

}  // namespace pnlidar::cli
