#include "pnlidar/io/pcd_header.h"

#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pnlidar::pcd {

namespace {

// A binary file that is not a PCD would otherwise be scanned to its end for a DATA line.
constexpr int kMaxHeaderLines = 200;
constexpr std::size_t kMaxHeaderLineLength = 65536;
constexpr std::uint64_t kMaxCount = 65536;

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

class HeaderParser {
 public:
  explicit HeaderParser(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw std::runtime_error(file_ + ":" + std::to_string(line_) + ": " + message);
  }

  std::uint64_t number(const std::string& word, const char* what) const {
    std::uint64_t v = 0;
    auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size())
      fail(std::string(what) + " must be a non-negative integer, not '" + word + "'");
    return v;
  }

  // The values after the keyword, one per field, checked against FIELDS.
  void expect_per_field(const std::vector<std::string>& w) const {
    if (h_.fields.empty()) fail(w[0] + " before FIELDS");
    if (w.size() - 1 != h_.fields.size())
      fail(w[0] + " has " + std::to_string(w.size() - 1) + " values but FIELDS names " +
           std::to_string(h_.fields.size()));
  }

  // Each entry once: PCL acts on every line it reads (it allocates what each POINTS line
  // says), so a second POINTS or FIELDS would be read by PCL other than checked here.
  void once(const std::string& key) {
    const std::string entry = key == "COLUMNS" ? "FIELDS" : key;
    const auto [it, first] = first_line_.emplace(entry, line_);
    if (!first) fail(entry + " appears twice (first at line " + std::to_string(it->second) + ")");
  }

  void line(const std::vector<std::string>& w) {
    const std::string& key = w[0];
    if (key == "VERSION") return;
    once(key);
    if (key == "FIELDS" || key == "COLUMNS") {
      if (w.size() < 2) fail("FIELDS names no field");
      h_.fields.clear();
      for (std::size_t i = 1; i < w.size(); ++i) h_.fields.push_back(PcdField{w[i]});
      return;
    }
    if (key == "SIZE") {
      expect_per_field(w);
      for (std::size_t i = 1; i < w.size(); ++i) {
        std::uint64_t s = number(w[i], "SIZE");
        if (s != 1 && s != 2 && s != 4 && s != 8) fail("SIZE " + w[i] + " is not 1, 2, 4 or 8");
        h_.fields[i - 1].size = int(s);
      }
      have_size_ = true;
      return;
    }
    if (key == "TYPE") {
      expect_per_field(w);
      for (std::size_t i = 1; i < w.size(); ++i) {
        if (w[i] != "F" && w[i] != "I" && w[i] != "U") fail("TYPE '" + w[i] + "' is not F, I or U");
        h_.fields[i - 1].type = w[i][0];
      }
      have_type_ = true;
      return;
    }
    if (key == "COUNT") {
      expect_per_field(w);
      for (std::size_t i = 1; i < w.size(); ++i) {
        std::uint64_t c = number(w[i], "COUNT");
        if (c == 0) fail("COUNT of field '" + h_.fields[i - 1].name + "' is 0");
        // The largest PCL descriptors have a few hundred elements; PCL keeps a point's size in
        // an int, which a count like 2^31 overflows (found by fuzzing).
        if (c > kMaxCount) fail("COUNT of field '" + h_.fields[i - 1].name + "' is " + w[i] + "; at most " + std::to_string(kMaxCount));
        h_.fields[i - 1].count = int(c);
      }
      return;
    }
    if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (w.size() != 2) fail(key + " takes one value");
      std::uint64_t v = number(w[1], key.c_str());
      (key == "WIDTH" ? h_.width : key == "HEIGHT" ? h_.height : h_.points) = v;
      (key == "WIDTH" ? have_width_ : key == "HEIGHT" ? have_height_ : have_points_) = true;
      return;
    }
    if (key == "VIEWPOINT") {
      if (w.size() != 8) fail("VIEWPOINT takes 7 values (tx ty tz qw qx qy qz)");
      return;
    }
    if (key == "DATA") {
      if (w.size() != 2 || (w[1] != "ascii" && w[1] != "binary" && w[1] != "binary_compressed"))
        fail("DATA must be ascii, binary or binary_compressed");
      h_.data = w[1];
      h_.data_line = line_;
      return;
    }
    fail("unknown header entry '" + key +
         "' (a PCD header has VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
  }

  // Rules across lines, reported at the DATA line.
  void finish() {
    if (h_.fields.empty()) fail("no FIELDS line before DATA");
    if (!have_size_ || !have_type_) fail("no SIZE or TYPE line before DATA");
    for (const auto& f : h_.fields)
      if (f.type == 'F' && f.size != 4 && f.size != 8)
        fail("field '" + f.name + "' is F with SIZE " + std::to_string(f.size) + " (floats are 4 or 8 bytes)");
    if (!have_points_) fail("no POINTS line before DATA");
    if (!have_width_ && !have_height_) h_.width = h_.points, h_.height = 1;
    if (!have_height_) h_.height = 1;
    if (h_.width * h_.height != h_.points)
      fail("WIDTH " + std::to_string(h_.width) + " x HEIGHT " + std::to_string(h_.height) +
           " is not POINTS " + std::to_string(h_.points));
    for (const char* axis : {"x", "y", "z"})
      if (!h_.find(axis)) fail(std::string("no '") + axis + "' field: a LiDAR scan needs x, y and z");
  }

  PcdHeader parse(std::istream& in) {
    std::string text;
    while (std::getline(in, text)) {
      ++line_;
      if (line_ > kMaxHeaderLines || text.size() > kMaxHeaderLineLength)
        fail("no DATA line in the first lines: not a PCD file");
      for (unsigned char c : text)
        if (c < 0x20 && c != '\t' && c != '\r') fail("binary bytes in the header: not a PCD file");
      auto w = split_words(text);
      // PCL ends its header at a line of only spaces, tabs or '\r' (and then reads whatever
      // follows as the body), so such a line is refused rather than skipped.
      if (w.empty() && !text.empty()) fail("a blank line of spaces or tabs in the header: PCL would end the header here");
      if (w.empty() || w[0][0] == '#') continue;
      line(w);
      if (!h_.data.empty()) {
        finish();
        return h_;
      }
    }
    if (line_ == 0) throw std::runtime_error(file_ + ": the file is empty");
    fail("the header ends without a DATA line");
  }

 private:
  const std::string& file_;
  int line_ = 0;
  std::map<std::string, int> first_line_;  // entry -> line it was first given on
  PcdHeader h_;
  bool have_size_ = false, have_type_ = false, have_width_ = false, have_height_ = false,
       have_points_ = false;
};

}  // namespace

const PcdField* PcdHeader::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

PcdHeader parse_pcd_header(std::istream& in, const std::string& file) {
  return HeaderParser(file).parse(in);
}

}  // namespace pnlidar::pcd
