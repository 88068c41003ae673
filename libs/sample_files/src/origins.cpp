// The origins file beside a sample file, and reading both back after a run that was killed.

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "pnlidar/learning/sample_files.h"
#include "text_lines.h"

namespace pnlidar::sample_files {

namespace {

constexpr std::string_view kHeader = "frame,port,sequence,cluster,track,evidence,expert";
constexpr std::string_view kHeaderWithoutEvidence = "frame,port,sequence,cluster,track,expert";

template <class Int>
Int field(std::string_view text, const char* name, Int lowest, const std::string& where, std::size_t line) {
  Int v = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || v < lowest)
    detail::bad_line(
        where, line,
        std::string(name) + " '" + std::string(text) + "' is not an integer of at least " + std::to_string(lowest));
  return v;
}

float evidence_field(std::string_view text, const std::string& where, std::size_t line) {
  float v = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v) || v < 0)
    detail::bad_line(where, line, "evidence '" + std::string(text) + "' is not a number of seconds >= 0");
  return v;
}

bool has_content(std::string_view text) { return text.find_first_not_of(" \t\r\n") != std::string_view::npos; }

}  // namespace

std::filesystem::path origins_path(const std::filesystem::path& file) {
  std::filesystem::path p = file;
  return p.replace_extension(".origins.csv");
}

std::string origins_header() { return std::string(kHeader) + "\n"; }

void append_origin(std::string& out, const Origin& o) {
  if (o.port.empty() || o.port.find_first_of(",\r\n") != std::string::npos)
    throw std::runtime_error("sample origin: port '" + o.port + "' must be non-empty, without commas or line breaks");
  if (o.expert.find_first_of("\r\n") != std::string::npos)
    throw std::runtime_error("sample origin: expert '" + o.expert + "' has a line break");
  out += std::to_string(o.frame);
  out += ',';
  out += o.port;
  out += ',';
  out += std::to_string(o.sequence);
  out += ',';
  out += std::to_string(o.cluster);
  out += ',';
  out += std::to_string(o.track);
  out += ',';
  if (!std::isfinite(o.evidence) || o.evidence < 0)
    throw std::runtime_error("sample origin: evidence " + std::to_string(o.evidence) + " is not a finite number >= 0");
  char number[32];
  out.append(number, std::to_chars(number, number + sizeof number, o.evidence).ptr);  // reads back bit for bit
  out += ',';
  out += o.expert;
  out += '\n';
}

std::string origins_text(const std::vector<Origin>& origins) {
  std::string out = origins_header();
  for (const Origin& o : origins) append_origin(out, o);
  return out;
}

std::vector<Origin> parse_origins(std::string_view text, const std::string& where, const ReadOptions& options,
                                  TornTail* torn) {
  std::vector<Origin> out;
  detail::cut_torn_tail(text, options, torn);
  bool header_seen = false;
  int columns = 7;
  detail::for_each_line(text, [&](std::size_t line, std::string_view rest) {
    if (!has_content(rest)) return;
    if (!header_seen) {
      if (rest == kHeaderWithoutEvidence)
        columns = 6;
      else if (rest != kHeader)
        detail::bad_line(where, line,
                         "expected the header '" + std::string(kHeader) + "', found '" + std::string(rest) + "'");
      header_seen = true;
      return;
    }
    std::string_view cells[7];
    for (int c = 0; c + 1 < columns; ++c) {
      const std::size_t comma = rest.find(',');
      if (comma == std::string_view::npos)
        detail::bad_line(where, line,
                         "has " + std::to_string(c + 1) + " of the " + std::to_string(columns) + " columns (" +
                             std::string(columns == 7 ? kHeader : kHeaderWithoutEvidence) + ")");
      cells[c] = rest.substr(0, comma);
      rest.remove_prefix(comma + 1);
    }
    cells[columns - 1] = rest;  // the expert may hold commas
    Origin o;
    o.frame = field<std::int64_t>(cells[0], "frame", -1, where, line);
    if (cells[1].empty()) detail::bad_line(where, line, "the port is empty");
    o.port = std::string(cells[1]);
    o.sequence = field<std::uint64_t>(cells[2], "sequence", 0, where, line);
    o.cluster = field<std::int32_t>(cells[3], "cluster", -1, where, line);
    o.track = field<std::int64_t>(cells[4], "track", -1, where, line);
    if (columns == 7) o.evidence = evidence_field(cells[5], where, line);
    o.expert = std::string(cells[columns - 1]);
    out.push_back(std::move(o));
  });
  return out;
}

Recorded read_recorded(const std::filesystem::path& file) {
  const ReadOptions tolerant{.drop_torn_tail = true};
  const auto origins_file = origins_path(file);
  Recorded r;
  const std::string rows_text = detail::read_text(file, "sample file");
  std::string_view complete_rows = rows_text;
  detail::cut_torn_tail(complete_rows, tolerant, nullptr);
  if (!has_content(complete_rows)) {
    if (!rows_text.empty()) {
      r.repaired = true;
      r.warnings.push_back(file.string() + ":1: dropped an incomplete last line (" + std::to_string(rows_text.size()) +
                           " bytes): the run was cut short while writing it");
    }
    return r;
  }
  const auto side = sidecar_path(file);
  const Sidecar about =
      parse_sidecar(detail::read_text(side, "sidecar (it says which features the rows are)"), side.string());
  TornTail torn_rows, torn_origins;
  r.samples = parse_rows(rows_text, about, file.string(), tolerant, &torn_rows);
  r.origins = parse_origins(detail::read_text(origins_file, "origins file (it says where each sample came from)"),
                            origins_file.string(), tolerant, &torn_origins);
  for (const auto& [torn, name] : {std::pair{torn_rows, file}, std::pair{torn_origins, origins_file}})
    if (torn.line > 0) {
      r.repaired = true;
      r.warnings.push_back(name.string() + ":" + std::to_string(torn.line) + ": dropped an incomplete last line (" +
                           std::to_string(torn.bytes) + " bytes): the run was cut short while writing it");
    }
  std::size_t n = std::min(r.samples.rows(), r.origins.size());
  if (r.samples.rows() != r.origins.size()) {
    r.repaired = true;
    r.warnings.push_back(file.string() + " has " + std::to_string(r.samples.rows()) + " rows but " +
                         origins_file.string() + " has " + std::to_string(r.origins.size()) +
                         " origins: keeping the first " + std::to_string(n));
  }
  if (r.repaired && n > 0) {
    // The write that was cut short is the last frame's: its remaining rows may be only part of it.
    const std::int64_t frame = r.origins[n - 1].frame;
    std::size_t first = n;
    while (first > 0 && r.origins[first - 1].frame == frame) --first;
    r.warnings.push_back("dropped the " + std::to_string(n - first) + " rows " +
                         (frame < 0 ? std::string("of the seed file") : "of frame " + std::to_string(frame)) +
                         " kept in " + file.string() + ": their write was cut short (a resumed run gets them again)");
    n = first;
  }
  r.samples.labels.resize(n);
  r.samples.values.resize(n * about.dimension);
  r.origins.resize(n);
  return r;
}

}  // namespace pnlidar::sample_files
