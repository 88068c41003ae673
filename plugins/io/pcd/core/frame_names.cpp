#include "frame_names.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace pnlidar::pcd {

namespace fs = std::filesystem;

namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

double to_double(std::string_view s) {
  double v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

bool is_pcd(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".pcd";
}

}  // namespace

FrameName parse_frame_name(std::string_view stem) {
  FrameName n;
  const std::size_t dot = stem.find('.');
  if (dot != std::string_view::npos) {
    std::string_view whole = stem.substr(0, dot), frac = stem.substr(dot + 1);
    if (all_digits(whole) && all_digits(frac)) {
      n.has_stamp = true;
      n.stamp = to_double(stem);
    }
    return n;
  }
  if (!all_digits(stem)) return n;
  if (stem.size() >= 10) {
    n.has_stamp = true;
    n.stamp = to_double(stem.substr(0, 10));
    if (stem.size() > 10) n.stamp += to_double(stem.substr(10)) * std::pow(10.0, -double(stem.size() - 10));
  } else {
    n.has_sequence = true;
    n.sequence = std::uint64_t(to_double(stem));
  }
  return n;
}

std::vector<fs::path> list_pcd_files(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw std::runtime_error(path.string() + ": no such file or folder");
  if (!fs::is_directory(st)) return {path};

  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(path, ec))
    if (entry.is_regular_file() && is_pcd(entry.path())) files.push_back(entry.path());
  if (ec) throw std::runtime_error(path.string() + ": cannot list the folder: " + ec.message());
  if (files.empty()) throw std::runtime_error(path.string() + ": the folder holds no .pcd file");

  // Keys computed once: L-CAS sequences hold ~10,000 files.
  struct Keyed {
    bool numeric;
    double value;
    std::string name;
    fs::path path;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(files.size());
  for (auto& p : files) {
    const FrameName n = parse_frame_name(p.stem().string());
    keyed.push_back({n.has_stamp || n.has_sequence, n.has_stamp ? n.stamp : double(n.sequence),
                     p.filename().string(), std::move(p)});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    if (a.numeric != b.numeric) return a.numeric;
    if (a.numeric && a.value != b.value) return a.value < b.value;
    return a.name < b.name;
  });
  files.clear();
  for (auto& k : keyed) files.push_back(std::move(k.path));
  return files;
}

std::string sequence_file_name(std::uint64_t sequence) {
  std::string s = std::to_string(sequence);
  return s.size() >= 6 ? s : std::string(6 - s.size(), '0') + s;
}

std::string stamp_file_name(double stamp) {
  if (!std::isfinite(stamp) || stamp < 0)
    throw std::invalid_argument("a stamp file name needs a finite, non-negative stamp, not " + std::to_string(stamp));
  char buf[400];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, stamp, std::chars_format::fixed);
  std::string s(buf, end);
  std::size_t dot = s.find('.');
  if (dot == std::string::npos) {
    s += '.';
    dot = s.size() - 1;
  }
  const std::size_t decimals = s.size() - dot - 1;
  if (decimals < 9) s.append(9 - decimals, '0');
  return s;
}

}  // namespace pnlidar::pcd
