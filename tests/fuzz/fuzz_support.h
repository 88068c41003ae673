#pragma once

// What the fuzz targets share: an input written to a file for the readers that take a path,
// and the rule every rejection must keep (a message that names its input).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace pnlidar::fuzz {

// A finding that is not a crash: the fuzzer must still stop and keep the input.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

// One file per process, rewritten for every input: in $TMPDIR (or /tmp), named after the
// target and the process so that parallel fuzzers never share one.
class InputFile {
 public:
  explicit InputFile(const std::string& name_with_extension) {
    const char* tmp = std::getenv("TMPDIR");
    path_ = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
            ("pnlidar-fuzz-" + std::to_string(::getpid()) + "-" + name_with_extension);
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) fail("cannot write the input file " + path_.string());
    return path_;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Every refusal says what it refused: the message is not empty and names the input.
inline void require_named(const std::exception& e, std::string_view name) {
  const std::string_view what = e.what();
  if (what.empty()) fail("an error without a message");
  if (what.find(name) == std::string_view::npos)
    fail("an error that does not name its input '" + std::string(name) + "': " + std::string(what));
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace pnlidar::fuzz
