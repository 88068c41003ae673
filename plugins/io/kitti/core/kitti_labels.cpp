#include "pnlidar/io/kitti_labels.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pnlidar/io/text_records.h"

namespace pnlidar::kitti {

namespace {

constexpr const char* kColumns = "type truncated occluded alpha left top right bottom h w l x y z ry";

}  // namespace

std::vector<KittiObject> parse_kitti_labels(std::string_view text, const std::string& file) {
  static const char* names[] = {"truncated", "occluded", "alpha", "left", "top", "right", "bottom",
                                "h",         "w",        "l",     "x",    "y",   "z",     "ry"};
  std::vector<KittiObject> objects;
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (w.size() != 15 && w.size() != 16)
      io::fail_at(file, line_no, "expected 15 columns (" + std::string(kColumns) + "), found " + std::to_string(w.size()));
    float v[14];
    for (int i = 0; i < 14; ++i) v[i] = io::parse_finite_float(w[std::size_t(i) + 1], file, line_no, names[i]);
    KittiObject o;
    o.type = w[0];
    o.truncated = v[0];
    // Checked before the conversion: a float beyond int's range has no int value (UB).
    const bool occluded_ok = v[1] == std::floor(v[1]) && (o.type == "DontCare" ? std::fabs(v[1]) <= 1000.0f
                                                                             : v[1] >= 0.0f && v[1] <= 3.0f);
    if (!occluded_ok) io::fail_at(file, line_no, "occluded must be 0, 1, 2 or 3, not '" + w[2] + "'");
    o.occluded = int(v[1]);
    o.alpha = v[2];
    o.bbox = {v[3], v[4], v[5], v[6]};
    o.h = v[7], o.w = v[8], o.l = v[9];
    o.x = v[10], o.y = v[11], o.z = v[12];
    o.ry = v[13];
    if (w.size() > 15) o.score = io::parse_finite_float(w[15], file, line_no, "score");
    if (o.type != "DontCare" && (o.h <= 0 || o.w <= 0 || o.l <= 0))
      io::fail_at(file, line_no, "h, w and l must be positive for a " + o.type);
    objects.push_back(std::move(o));
  }
  return objects;
}

std::vector<KittiObject> read_kitti_labels(const std::filesystem::path& file) {
  return parse_kitti_labels(io::read_text_file(file, "the label file"), file.string());
}

std::string format_kitti_label(const KittiObject& o) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s %.2f %d %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f",
                o.type.c_str(), double(o.truncated), o.occluded, double(o.alpha), double(o.bbox[0]),
                double(o.bbox[1]), double(o.bbox[2]), double(o.bbox[3]), double(o.h), double(o.w), double(o.l),
                double(o.x), double(o.y), double(o.z), double(o.ry));
  if (!o.score) return buf;
  char score[32];
  std::snprintf(score, sizeof score, " %.4f", double(*o.score));
  return std::string(buf) + score;
}

std::optional<std::string> class_of_kitti_type(std::string_view type) {
  if (type == "DontCare") return std::nullopt;
  if (type == "Person_sitting") return "pedestrian";
  std::string cls(type);
  for (char& c : cls) c = char(std::tolower(static_cast<unsigned char>(c)));
  return cls;
}

std::string kitti_type_of_class(std::string_view cls) {
  std::string type(cls);
  if (!type.empty()) type[0] = char(std::toupper(static_cast<unsigned char>(type[0])));
  return type;
}

std::uint8_t class_code(std::string_view cls) {
  for (std::size_t i = 0; i < kClassCodes.size(); ++i)
    if (cls == kClassCodes[i]) return std::uint8_t(i + 1);
  return kOtherClassCode;
}

}  // namespace pnlidar::kitti
