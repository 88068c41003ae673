#pragma once

// Labelled feature rows on disk: a LIBSVM-format text file ("+1 1:v 2:v ...", one row a line,
// every dimension written, values as %.9g, so a float reads back bit for bit) and a JSON sidecar
// "<file>.json" {"signature": ..., "dimension": N} that says which feature set the rows are of.
// Framework-free (std and nlohmann-json). Writers return text: the caller writes it (atomically,
// for whole files). The readers can read back files a killed process was appending to.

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

// How the readers treat the end of a file that a process may have been killed while appending to.
struct ReadOptions {
  // Drop a last line that lacks its newline instead of reading it: the writers here end every
  // line with one, so such a line is a write cut short, at best part of a row. Off: the line is
  // read like any other (hand-written files often end without a newline).
  bool drop_torn_tail = false;
};

// What drop_torn_tail dropped.
struct TornTail {
  std::size_t line = 0;   // its line number; 0: the file ended with a newline, nothing dropped
  std::size_t bytes = 0;  // its length
};

// Reads rows of `about.dimension` values. Labels are +1, 1 or -1; indices increase and lie in
// 1..dimension, absent ones are 0 (sparse LIBSVM lines read too); blank lines are skipped.
// Throws std::runtime_error "<where>:<line>: ..." for the first bad line (a torn last line is
// not bad when options.drop_torn_tail: it is dropped and described in `torn`).
SampleTable parse_rows(std::string_view text, const Sidecar& about, const std::string& where,
                       const ReadOptions& options = {}, TornTail* torn = nullptr);

// Reads `file` and its sidecar; errors name the file (and line).
SampleTable read(const std::filesystem::path& file, const ReadOptions& options = {}, TornTail* torn = nullptr);

// Where each row of a sample file came from: "<stem>.origins.csv" beside "<stem>.libsvm", one line
// per row in the same order, after the header line "frame,port,sequence,cluster,track,evidence,expert"
// (files of earlier versions, without the evidence column, read with evidence 0).
struct Origin {
  std::int64_t frame = -1;     // the frame (header sequence) of the batch it arrived in; -1: not from a frame
  std::string port;            // the learner's input it arrived on ("file": a seed file)
  std::uint64_t sequence = 0;  // the frame of its cluster
  std::int32_t cluster = -1;   // -1: unknown
  std::int64_t track = -1;     // -1: none
  std::string expert;          // may hold commas (the last column), never a line break
  float evidence = 0;          // s of consistent evidence behind the label (SampleOrigin::evidence)
};

std::filesystem::path origins_path(const std::filesystem::path& file);
// The header line, with its newline: how an origins file starts.
std::string origins_header();
// Appends one line. Throws std::runtime_error for a port with a comma or a port or expert with a
// line break: the file could not be read back.
void append_origin(std::string& out, const Origin& origin);
// The header, then every origin.
std::string origins_text(const std::vector<Origin>& origins);
// Reads an origins file's text (empty text: no origins). Throws std::runtime_error
// "<where>:<line>: ..." for a wrong header or a bad line; blank lines are skipped.
std::vector<Origin> parse_origins(std::string_view text, const std::string& where, const ReadOptions& options = {},
                                  TornTail* torn = nullptr);

// What a learner appended to a sample file and its origins file, read back to continue a run.
struct Recorded {
  SampleTable samples;          // the rows kept
  std::vector<Origin> origins;  // one per kept row
  // Something was dropped: the files hold more than `samples`, and should be rewritten from it
  // before anything is appended to them.
  bool repaired = false;
  std::vector<std::string> warnings;  // one per repair, naming the file
};

// Reads `file`, its sidecar and its origins file after a run that may have been killed while
// writing them. A torn last line of either file is dropped; the two are cut to the shorter, so
// that row k still has origin k; and when anything was dropped, so are the remaining rows of the
// last frame, whose write was cut short (a resumed run learns that frame again when the source
// replays it). A bad line elsewhere, or a row count without origins, is an error naming the file
// and line. A sample file with no complete row needs no sidecar.
Recorded read_recorded(const std::filesystem::path& file);

}  // namespace pnlidar::sample_files
