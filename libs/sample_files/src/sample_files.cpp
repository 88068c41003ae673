#include "pnlidar/learning/sample_files.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "text_lines.h"

namespace pnlidar::sample_files {

namespace {

using detail::bad_line;
using detail::read_text;

std::string_view next_token(std::string_view& rest) {
  const std::size_t start = rest.find_first_not_of(" \t");
  if (start == std::string_view::npos) return rest = {}, std::string_view{};
  rest.remove_prefix(start);
  const std::size_t end = std::min(rest.find_first_of(" \t"), rest.size());
  std::string_view token = rest.substr(0, end);
  rest.remove_prefix(end);
  return token;
}

}  // namespace

std::filesystem::path sidecar_path(const std::filesystem::path& file) { return file.string() + ".json"; }

std::string sidecar_text(const Sidecar& about) {
  return nlohmann::json{{"signature", about.signature}, {"dimension", about.dimension}}.dump(2) + "\n";
}

Sidecar parse_sidecar(std::string_view text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a parse_error, or out_of_range: a number too large
    throw std::runtime_error(where + ": not a JSON sidecar (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("signature") || !j["signature"].is_string() ||
      j["signature"].get<std::string>().empty())
    throw std::runtime_error(where +
                             ": the sidecar needs a non-empty string \"signature\" (the feature set of the rows)");
  if (!j.contains("dimension") || !j["dimension"].is_number_integer() || j["dimension"].get<std::int64_t>() < 1 ||
      j["dimension"].get<std::int64_t>() > std::int64_t(UINT32_MAX))
    throw std::runtime_error(where + ": the sidecar needs a positive integer \"dimension\"");
  return {j["signature"].get<std::string>(), j["dimension"].get<std::uint32_t>()};
}

void append_row(std::string& out, std::int8_t label, std::span<const float> row) {
  out += label > 0 ? "+1" : "-1";
  char buf[48];
  for (std::size_t i = 0; i < row.size(); ++i) {
    char* p = buf;
    *p++ = ' ';
    p = std::to_chars(p, buf + sizeof buf, i + 1).ptr;
    *p++ = ':';
    // %.9g without the locale: nine significant digits restore any float exactly.
    p = std::to_chars(p, buf + sizeof buf, row[i], std::chars_format::general, 9).ptr;
    out.append(buf, p);
  }
  out += '\n';
}

std::string rows_text(const SampleTable& table) {
  std::string out;
  for (std::size_t k = 0; k < table.rows(); ++k) append_row(out, table.labels[k], table.row(k));
  return out;
}

SampleTable parse_rows(std::string_view text, const Sidecar& about, const std::string& where,
                       const ReadOptions& options, TornTail* torn) {
  SampleTable t;
  t.about = about;
  detail::cut_torn_tail(text, options, torn);
  detail::for_each_line(text, [&](std::size_t line_no, std::string_view rest) {
    const std::string_view label = next_token(rest);
    if (label.empty()) return;
    if (label == "+1" || label == "1")
      t.labels.push_back(1);
    else if (label == "-1")
      t.labels.push_back(-1);
    else
      bad_line(where, line_no, "label '" + std::string(label) + "' is not +1 or -1");
    t.values.resize(t.values.size() + about.dimension, 0.0f);
    float* row = t.values.data() + t.values.size() - about.dimension;
    std::uint64_t previous = 0;
    for (std::string_view item = next_token(rest); !item.empty(); item = next_token(rest)) {
      const std::size_t colon = item.find(':');
      std::uint64_t index = 0;
      std::string_view number = colon == std::string_view::npos ? std::string_view{} : item.substr(colon + 1);
      auto [ip, iec] = std::from_chars(item.data(), item.data() + std::min(colon, item.size()), index);
      if (colon == std::string_view::npos || iec != std::errc() || ip != item.data() + colon || number.empty())
        bad_line(where, line_no, "'" + std::string(item) + "' is not index:value");
      if (index < 1 || index > about.dimension)
        bad_line(where, line_no,
                 "feature index " + std::to_string(index) + " is outside 1.." + std::to_string(about.dimension) +
                     " (the sidecar's dimension)");
      if (index <= previous)
        bad_line(
            where, line_no,
            "feature indices must increase (" + std::to_string(index) + " after " + std::to_string(previous) + ")");
      previous = index;
      if (number.front() == '+') number.remove_prefix(1);
      float v = 0;
      auto [vp, vec] = std::from_chars(number.data(), number.data() + number.size(), v);
      if (vec != std::errc() || vp != number.data() + number.size() || !std::isfinite(v))
        bad_line(where, line_no,
                 "value '" + std::string(item.substr(colon + 1)) + "' of feature " + std::to_string(index) +
                     " is not a finite number");
      row[index - 1] = v;
    }
  });
  return t;
}

SampleTable read(const std::filesystem::path& file, const ReadOptions& options, TornTail* torn) {
  const auto side = sidecar_path(file);
  const Sidecar about = parse_sidecar(read_text(side, "sidecar (it says which features the rows are)"), side.string());
  return parse_rows(read_text(file, "sample file"), about, file.string(), options, torn);
}

}  // namespace pnlidar::sample_files
