#include "pnlidar/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace pnlidar {

namespace {
std::atomic<int> g_level{int(LogLevel::Info)};
std::mutex g_write_mutex;
const char* tag(LogLevel l) {
  switch (l) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warn: return "warn";
    case LogLevel::Error: return "error";
    default: return "";
  }
}
}  // namespace

void set_log_level(LogLevel level) { g_level = int(level); }
LogLevel log_level() { return LogLevel(g_level.load()); }

bool parse_log_level(std::string_view text, LogLevel& out) {
  static const std::pair<std::string_view, LogLevel> names[] = {
      {"debug", LogLevel::Debug}, {"info", LogLevel::Info}, {"warn", LogLevel::Warn},
      {"error", LogLevel::Error}, {"off", LogLevel::Off}};
  for (auto& [n, l] : names)
    if (n == text) return out = l, true;
  return false;
}

void Logger::write(LogLevel level, std::string_view message) const {
  if (level < log_level()) return;
  std::lock_guard lock(g_write_mutex);
  std::fprintf(stderr, "[%s] %s: %.*s\n", tag(level), channel_.c_str(), int(message.size()),
               message.data());
}

}  // namespace pnlidar
