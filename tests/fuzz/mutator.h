#pragma once

// Random mutations of seed inputs, for the standalone fuzz driver (no coverage guidance).

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace pnlidar::fuzz {

// The tokens of a libFuzzer dictionary: lines `name="value"` or `"value"`, with \\, \" and
// \xNN escapes; `#` comments. Throws std::runtime_error naming the file and line.
std::vector<std::string> read_dictionary(const std::filesystem::path& file);

class Mutator {
 public:
  Mutator(std::uint64_t seed, std::vector<std::string> dictionary);
  // A copy of one of `seeds`, changed by one to four random edits.
  std::vector<std::uint8_t> mutate(const std::vector<std::vector<std::uint8_t>>& seeds);

 private:
  void edit(std::vector<std::uint8_t>& bytes, const std::vector<std::vector<std::uint8_t>>& seeds);
  void replace_number(std::vector<std::uint8_t>& bytes);
  std::size_t position(std::size_t size);
  std::mt19937_64 rng_;
  std::vector<std::string> dictionary_;
};

}  // namespace pnlidar::fuzz
