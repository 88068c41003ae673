#pragma once

// Labelled feature rows on disk: a LIBSVM-format text file ("+1 1:v 2:v ...", one row a line,
// every dimension written, values as %.9g, so a float reads back bit for bit) and a JSON sidecar
// "<file>.json" {"signature": ..., "dimension": N} that says which feature set the rows are of.
// Framework-free (std and nlohmann-json). Writers return text: the caller writes it (atomically,
// for whole files).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::sample_files {

struct Sidecar {
  std::string signature;
  std::uint32_t dimension = 0;
};

struct SampleTable {
  Sidecar about;
  std::vector<float> values;        // rows() * about.dimension, row-major
  std::vector<std::int8_t> labels;  // +1 / -1 per row
  std::size_t rows() const { return labels.size(); }
  std::span<const float> row(std::size_t k) const { return {values.data() + k * about.dimension, about.dimension}; }
};

// "<file>.json".
std::filesystem::path sidecar_path(const std::filesystem::path& file);
std::string sidecar_text(const Sidecar& about);
// Throws std::runtime_error naming `where` (a file name) for anything but an object with a
// string "signature" and a positive integer "dimension".
Sidecar parse_sidecar(std::string_view text, const std::string& where);

// Appends one row: "+1" or "-1", then " i:v" for i = 1..row.size(), then a newline.
void append_row(std::string& out, std::int8_t label, std::span<const float> row);
std::string rows_text(const SampleTable& table);

// Reads rows of `about.dimension` values. Labels are +1, 1 or -1; indices increase and lie in
// 1..dimension, absent ones are 0 (sparse LIBSVM lines read too); blank lines are skipped.
// Throws std::runtime_error "<where>:<line>: ..." for the first bad line.
SampleTable parse_rows(std::string_view text, const Sidecar& about, const std::string& where);

// Reads `file` and its sidecar; errors name the file (and line).
SampleTable read(const std::filesystem::path& file);

}  // namespace pnlidar::sample_files
