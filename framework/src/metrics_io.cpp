#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "pnlidar/executor.h"
#include "pnlidar/version.h"

namespace pnlidar {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  fs::path tmp = path;
  tmp += fmt::format(".tmp.{}", ::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RuntimeError(fmt::format("{}: cannot write: {}", tmp.string(), std::strerror(errno)));
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw RuntimeError(fmt::format("{}: write failed: {}", tmp.string(), std::strerror(e)));
    }
    p += n;
    left -= std::size_t(n);
  }
  // The data must be on disk before the rename makes it the file's content.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    throw RuntimeError(fmt::format("{}: flush failed: {}", tmp.string(), std::strerror(e)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    throw RuntimeError(fmt::format("{}: rename failed: {}", path.string(), std::strerror(e)));
  }
}

namespace {
nlohmann::json timing_json(const StageTiming& t) {
  nlohmann::json j = {{"calls", t.calls},   {"mean_ms", t.mean_ms}, {"median_ms", t.median_ms},
                      {"p95_ms", t.p95_ms}, {"max_ms", t.max_ms},   {"total_ms", t.total_ms}};
  if (!t.type.empty()) j["type"] = t.type;
  return j;
}
}  // namespace

nlohmann::json timings_json(const RunReport& report) {
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& t : report.timings) stages[t.name] = timing_json(t);
  double fps = report.wall_s > 0 ? double(report.frames) / report.wall_s : 0.0;
  return {{"frames", report.frames}, {"frames_skipped", report.frames_skipped}, {"skip_errors", report.skip_errors},
          {"wall_s", report.wall_s}, {"frames_per_s", fps},
          {"frame", timing_json(report.frame_timing)},
          {"frame_during_background_tasks", timing_json(report.frame_timing_busy)},
          {"frame_without_background_tasks", timing_json(report.frame_timing_idle)},
          {"stages", stages}};
}

namespace {
nlohmann::json param_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}
}  // namespace

nlohmann::json pipeline_json(const ValidatedPipeline& vp) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : vp.stages) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [name, entry] : s.params.all()) params[name] = param_json(entry.value);
    nlohmann::json inputs = nlohmann::json::object();
    if (s.info)
      for (std::size_t k = 0; k < s.input_streams.size(); ++k)
        if (s.input_streams[k] >= 0)
          inputs[s.info->contract.inputs()[k].name] = vp.streams[std::size_t(s.input_streams[k])].name;
    stages.push_back({{"name", s.config.name}, {"type", s.config.type}, {"library", s.info ? s.info->library : ""},
                      {"inputs", inputs}, {"params", params}});
  }
  return {{"pipeline", vp.spec.file.string()}, {"name", vp.spec.name},       {"seed", vp.spec.seed},
          {"overrides", vp.spec.overrides},    {"framework_version", PNLIDAR_VERSION_STRING},
          {"stages", stages}};
}

void write_run_outputs(const RunReport& report, const std::filesystem::path& dir) {
  write_file_atomically(dir / "metrics.json", report.metrics.dump(2) + "\n");
  write_file_atomically(dir / "timings.json", timings_json(report).dump(2) + "\n");
  write_file_atomically(dir / "frame_times.csv", report.frame_times_csv);
  nlohmann::json run = report.run_info;
  const char* outcomes[] = {"completed", "stopped", "config_error", "runtime_error"};
  run["outcome"] = outcomes[int(report.outcome)];
  run["frames"] = report.frames;
  if (!report.error.empty()) run["error"] = report.error;
  write_file_atomically(dir / "run.json", run.dump(2) + "\n");
}

}  // namespace pnlidar
