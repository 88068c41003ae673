#include "pcd_reader.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pnlidar::velodyne::testing {

PcdCloud read_binary_pcd(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<std::string> names;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  PcdCloud c;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "FIELDS") for (std::string s; ls >> s;) names.push_back(s);
    if (key == "SIZE") for (int s; ls >> s;) sizes.push_back(s);
    if (key == "TYPE") for (char s; ls >> s;) types.push_back(s);
    if (key == "COUNT") for (int s; ls >> s;) counts.push_back(s);
    if (key == "POINTS") ls >> c.points;
    if (key == "DATA") {
      std::string kind;
      ls >> kind;
      if (kind != "binary") throw std::runtime_error(file.string() + ": DATA " + kind + " is not binary");
      break;
    }
  }
  if (names.empty() || names.size() != sizes.size() || names.size() != types.size())
    throw std::runtime_error(file.string() + ": bad PCD header");
  if (counts.empty()) counts.assign(names.size(), 1);
  std::size_t step = 0;
  for (std::size_t i = 0; i < names.size(); ++i) step += std::size_t(sizes[i] * counts[i]);
  std::vector<unsigned char> data(step * c.points);
  in.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size()));
  if (std::size_t(in.gcount()) != data.size()) throw std::runtime_error(file.string() + ": data cut short");
  std::size_t offset = 0;
  for (std::size_t f = 0; f < names.size(); ++f) {
    auto& out = c.fields[names[f]];
    out.resize(c.points);
    for (std::size_t i = 0; i < c.points; ++i) {
      const unsigned char* p = data.data() + i * step + offset;
      double v = 0;
      if (types[f] == 'F' && sizes[f] == 4) { float x; std::memcpy(&x, p, 4); v = x; }
      else if (types[f] == 'F' && sizes[f] == 8) { std::memcpy(&v, p, 8); }
      else if (types[f] == 'U' && sizes[f] == 1) v = p[0];
      else if (types[f] == 'U' && sizes[f] == 2) { std::uint16_t x; std::memcpy(&x, p, 2); v = x; }
      else if (types[f] == 'U' && sizes[f] == 4) { std::uint32_t x; std::memcpy(&x, p, 4); v = x; }
      else throw std::runtime_error(file.string() + ": unsupported field type");
      out[i] = v;
    }
    offset += std::size_t(sizes[f] * counts[f]);
  }
  return c;
}

}  // namespace pnlidar::velodyne::testing
