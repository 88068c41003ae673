#include "mutator.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <stdexcept>

namespace pnlidar::fuzz {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = char(std::tolower(static_cast<unsigned char>(c)));
  return c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
}

std::string unescape_token(const std::string& quoted, const std::string& where) {
  std::string out;
  for (std::size_t i = 0; i < quoted.size(); ++i) {
    if (quoted[i] != '\\') { out += quoted[i]; continue; }
    if (++i == quoted.size()) throw std::runtime_error(where + ": a '\\' ends the token");
    if (quoted[i] == 'x') {
      const int hi = i + 1 < quoted.size() ? hex_digit(quoted[i + 1]) : -1;
      const int lo = i + 2 < quoted.size() ? hex_digit(quoted[i + 2]) : -1;
      if (hi < 0 || lo < 0) throw std::runtime_error(where + ": \\x needs two hex digits");
      out += char(hi * 16 + lo);
      i += 2;
    } else {
      out += quoted[i];
    }
  }
  return out;
}

// Values that break parsers: limits, signs, non-numbers, huge counts.
constexpr std::array<const char*, 16> kInterestingNumbers = {
    "0", "-1", "1", "-0", "65535", "65536", "2147483647", "-2147483649", "4294967296",
    "18446744073709551616", "1e308", "-1e400", "nan", "inf", "0.0000001", "99999999999999999999"};
constexpr std::array<std::uint8_t, 8> kInterestingBytes = {0x00, 0x01, 0x7f, 0x80, 0xff, 0xfe, '\n', ' '};

}  // namespace

std::vector<std::string> read_dictionary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the dictionary");
  std::vector<std::string> tokens;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto open = line.find('"'), close = line.rfind('"');
    const std::string where = file.string() + ":" + std::to_string(number);
    if (open == std::string::npos || close <= open) throw std::runtime_error(where + ": expected \"token\"");
    tokens.push_back(unescape_token(line.substr(open + 1, close - open - 1), where));
  }
  return tokens;
}

Mutator::Mutator(std::uint64_t seed, std::vector<std::string> dictionary)
    : rng_(seed), dictionary_(std::move(dictionary)) {}

std::size_t Mutator::position(std::size_t size) { return size == 0 ? 0 : std::size_t(rng_() % (size + 1)); }

std::vector<std::uint8_t> Mutator::mutate(const std::vector<std::vector<std::uint8_t>>& seeds) {
  std::vector<std::uint8_t> bytes = seeds[rng_() % seeds.size()];
  const int edits = 1 + int(rng_() % 4);
  for (int e = 0; e < edits; ++e) edit(bytes, seeds);
  return bytes;
}

// The ASCII number nearest a random place becomes an interesting one.
void Mutator::replace_number(std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return;
  std::size_t at = rng_() % bytes.size();
  while (at < bytes.size() && !std::isdigit(bytes[at])) ++at;
  if (at == bytes.size()) return;
  std::size_t end = at;
  while (end < bytes.size() && (std::isdigit(bytes[end]) || bytes[end] == '.' || bytes[end] == 'e')) ++end;
  const std::string number = kInterestingNumbers[rng_() % kInterestingNumbers.size()];
  bytes.erase(bytes.begin() + std::ptrdiff_t(at), bytes.begin() + std::ptrdiff_t(end));
  bytes.insert(bytes.begin() + std::ptrdiff_t(at), number.begin(), number.end());
}

void Mutator::edit(std::vector<std::uint8_t>& bytes, const std::vector<std::vector<std::uint8_t>>& seeds) {
  const std::size_t n = bytes.size();
  switch (rng_() % 9) {
    case 0:  // flip a bit
      if (n) bytes[rng_() % n] ^= std::uint8_t(1u << (rng_() % 8));
      break;
    case 1:  // an interesting byte
      if (n) bytes[rng_() % n] = kInterestingBytes[rng_() % kInterestingBytes.size()];
      break;
    case 2:  // cut the end off
      bytes.resize(position(n));
      break;
    case 3: {  // delete a run
      const std::size_t at = position(n), len = std::min<std::size_t>(n - at, 1 + rng_() % 16);
      bytes.erase(bytes.begin() + std::ptrdiff_t(at), bytes.begin() + std::ptrdiff_t(at + len));
      break;
    }
    case 4: {  // repeat a run
      const std::size_t at = position(n), len = std::min<std::size_t>(n - at, 1 + rng_() % 64);
      std::vector<std::uint8_t> run(bytes.begin() + std::ptrdiff_t(at), bytes.begin() + std::ptrdiff_t(at + len));
      bytes.insert(bytes.begin() + std::ptrdiff_t(at), run.begin(), run.end());
      break;
    }
    case 5: {  // splice: this input's head, another's tail
      const auto& other = seeds[rng_() % seeds.size()];
      const std::size_t at = position(n), from = position(other.size());
      bytes.resize(at);
      bytes.insert(bytes.end(), other.begin() + std::ptrdiff_t(from), other.end());
      break;
    }
    case 6:  // a dictionary token
      if (!dictionary_.empty()) {
        const std::string& token = dictionary_[rng_() % dictionary_.size()];
        bytes.insert(bytes.begin() + std::ptrdiff_t(position(n)), token.begin(), token.end());
      }
      break;
    case 7:
      replace_number(bytes);
      break;
    default:  // random bytes overwrite a run
      for (std::size_t k = 0, at = position(n); k < 1 + rng_() % 8 && at + k < n; ++k) bytes[at + k] = std::uint8_t(rng_());
      break;
  }
}

}  // namespace pnlidar::fuzz
