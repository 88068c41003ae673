#include "lcas_labels.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pnlidar/io/text_records.h"

namespace pnlidar::pcd {

namespace {

constexpr const char* kColumns = "class cx cy cz minx miny minz maxx maxy maxz visibility";

// %g: the shortest of fixed and scientific with 6 significant digits, as an ostream writes.
std::string six_digits(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", double(v));
  return buf;
}

}  // namespace

std::vector<LcasLabel> parse_lcas_labels(std::string_view text, const std::string& file) {
  static const char* names[] = {"cx", "cy", "cz", "minx", "miny", "minz", "maxx", "maxy", "maxz"};
  std::vector<LcasLabel> labels;
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty() || w[0][0] == '#') continue;
    if (w.size() != 11)
      io::fail_at(file, line_no, "expected 11 columns (" + std::string(kColumns) + "), found " + std::to_string(w.size()));
    if (w[0] == "dontcare") continue;
    LcasLabel l;
    l.cls = w[0];
    float v[9];
    for (int i = 0; i < 9; ++i) v[i] = io::parse_finite_float(w[std::size_t(i) + 1], file, line_no, names[i]);
    l.centroid = {v[0], v[1], v[2]};
    l.min = {v[3], v[4], v[5]};
    l.max = {v[6], v[7], v[8]};
    for (int a = 0; a < 3; ++a)
      if (l.min[a] > l.max[a])
        io::fail_at(file, line_no, std::string("box ") + names[3 + a] + " " + w[std::size_t(a) + 4] + " is above " +
                                names[6 + a] + " " + w[std::size_t(a) + 7]);
    if (w[10] != "0" && w[10] != "1")
      io::fail_at(file, line_no, "visibility must be 0 (visible) or 1 (partly visible), not '" + w[10] + "'");
    l.visibility = w[10] == "1" ? 1 : 0;
    labels.push_back(std::move(l));
  }
  return labels;
}

std::vector<LcasLabel> read_lcas_labels(const std::filesystem::path& file) {
  return parse_lcas_labels(io::read_text_file(file, "the label file"), file.string());
}

std::string format_lcas_label(const LcasLabel& l) {
  std::string s = l.cls;
  for (const auto* a : {&l.centroid, &l.min, &l.max})
    for (float v : *a) s.append(" ").append(six_digits(v));
  s += l.visibility == 0 ? " 0" : " 1";
  return s;
}

}  // namespace pnlidar::pcd
