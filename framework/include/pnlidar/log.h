#pragma once

#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "pnlidar/export.h"

namespace pnlidar {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3, Off = 4 };

// Process-wide threshold; messages below it are dropped. Thread-safe.
PNLIDAR_API void set_log_level(LogLevel level);
PNLIDAR_API LogLevel log_level();
PNLIDAR_API bool parse_log_level(std::string_view text, LogLevel& out);

// A log channel named after its owner (a stage instance, the loader, ...). Lines go to
// stderr as "[warn] cluster: message", whole lines at a time even from several threads.
class PNLIDAR_API Logger {
 public:
  explicit Logger(std::string channel = "pnlidar") : channel_(std::move(channel)) {}

  template <class... A>
  void debug(fmt::format_string<A...> f, A&&... a) const { emit(LogLevel::Debug, f, std::forward<A>(a)...); }
  template <class... A>
  void info(fmt::format_string<A...> f, A&&... a) const { emit(LogLevel::Info, f, std::forward<A>(a)...); }
  template <class... A>
  void warn(fmt::format_string<A...> f, A&&... a) const { emit(LogLevel::Warn, f, std::forward<A>(a)...); }
  template <class... A>
  void error(fmt::format_string<A...> f, A&&... a) const { emit(LogLevel::Error, f, std::forward<A>(a)...); }

  void write(LogLevel level, std::string_view message) const;
  const std::string& channel() const { return channel_; }

 private:
  template <class... A>
  void emit(LogLevel level, fmt::format_string<A...> f, A&&... a) const {
    if (level < log_level()) return;
    write(level, fmt::format(f, std::forward<A>(a)...));
  }
  std::string channel_;
};

}  // namespace pnlidar
