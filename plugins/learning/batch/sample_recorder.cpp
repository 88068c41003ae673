#include "sample_recorder.h"

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include <stdexcept>

#include "pnlidar/executor.h"

namespace pnlidar::plugins {

namespace {

std::uint64_t unsigned_entry(const nlohmann::json& r, const char* key, const std::filesystem::path& file,
                             std::size_t i) {
  if (!r.is_object() || !r.contains(key) || !r[key].is_number_unsigned())
    throw std::runtime_error(fmt::format("{}: entry {} has no unsigned integer '{}'", file.string(), i, key));
  return r[key].get<std::uint64_t>();
}

// The rounds an earlier run recorded, 0, 1, 2, ... in order.
std::vector<GivenRound> read_rounds(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};  // no round was given out
  nlohmann::json rounds;
  try {
    rounds = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // a parse_error, or out_of_range: a number too large
    throw std::runtime_error(fmt::format("{}: not a rounds file ({})", file.string(), e.what()));
  }
  if (!rounds.is_array()) throw std::runtime_error(file.string() + ": not a rounds file (a JSON array)");
  std::vector<GivenRound> out;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const auto& r = rounds[i];
    GivenRound g;
    g.round = unsigned_entry(r, "round", file, i);
    g.sequence = unsigned_entry(r, "sequence", file, i);
    g.positives = unsigned_entry(r, "positives", file, i);
    g.negatives = unsigned_entry(r, "negatives", file, i);
    g.rows = unsigned_entry(r, "rows", file, i);
    if (r.contains("arrived_positives")) g.arrived_positives = unsigned_entry(r, "arrived_positives", file, i);
    if (r.contains("arrived_negatives")) g.arrived_negatives = unsigned_entry(r, "arrived_negatives", file, i);
    if (g.round != i)
      throw std::runtime_error(fmt::format("{}: entry {} is round {}; rounds must be 0, 1, 2, ...", file.string(), i,
                                           g.round));
    out.push_back(g);
  }
  return out;
}

}  // namespace

nlohmann::json GivenRound::to_json() const {
  nlohmann::json j = {
      {"round", round}, {"sequence", sequence}, {"positives", positives}, {"negatives", negatives}, {"rows", rows}};
  if (arrived_positives) j["arrived_positives"] = *arrived_positives;
  if (arrived_negatives) j["arrived_negatives"] = *arrived_negatives;
  return j;
}

nlohmann::json to_json(const std::vector<GivenRound>& rounds) {
  nlohmann::json out = nlohmann::json::array();
  for (const GivenRound& r : rounds) out.push_back(r.to_json());
  return out;
}

void SampleRecorder::name_files(const std::filesystem::path& dir, const std::string& stage) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  samples_path_ = dir / (stage + ".libsvm");
  origins_path_ = sample_files::origins_path(samples_path_);
  rounds_path_ = dir / (stage + "_rounds.json");
}

void SampleRecorder::open_streams(std::ios::openmode mode) {
  samples_.open(samples_path_, std::ios::binary | mode);
  if (!samples_) throw std::runtime_error(fmt::format("cannot write the sample file {}: {}", samples_path_.string(), std::strerror(errno)));
  origins_.open(origins_path_, std::ios::binary | mode);
  if (!origins_) throw std::runtime_error(fmt::format("cannot write the origins file {}: {}", origins_path_.string(), std::strerror(errno)));
}

void SampleRecorder::start(const std::filesystem::path& dir, const std::string& stage) {
  name_files(dir, stage);
  std::error_code ec;
  std::filesystem::remove(sample_files::sidecar_path(samples_path_), ec);  // written again once the features are known
  open_streams(std::ios::trunc);
  append("", sample_files::origins_header());
  write_rounds({});
}

RecordedRun SampleRecorder::resume(const std::filesystem::path& dir, const std::string& stage) {
  name_files(dir, stage);
  RecordedRun run;
  if (!std::filesystem::exists(samples_path_)) {
    start(dir, stage);
    return run;
  }
  run.found = true;
  run.recorded = sample_files::read_recorded(samples_path_);
  run.rounds = read_rounds(rounds_path_);
  if (run.recorded.repaired) {
    // Appending after a torn line would glue the next row to it: rewrite what was kept first.
    write_file_atomically(samples_path_, sample_files::rows_text(run.recorded.samples));
    write_file_atomically(origins_path_, sample_files::origins_text(run.recorded.origins));
  }
  open_streams(std::ios::app);
  if (std::filesystem::file_size(origins_path_) == 0) append("", sample_files::origins_header());
  return run;
}

void SampleRecorder::write_sidecar(const sample_files::Sidecar& about) const {
  if (!samples_path_.empty())
    write_file_atomically(sample_files::sidecar_path(samples_path_), sample_files::sidecar_text(about));
}

void SampleRecorder::append(std::string_view rows, std::string_view origins) {
  if (!active()) return;
  // Rows first: a run killed between the two writes leaves rows without origins, which reading
  // back cuts off.
  if (!rows.empty()) {
    samples_.write(rows.data(), std::streamsize(rows.size()));
    samples_.flush();
    if (!samples_) throw std::runtime_error(fmt::format("writing the sample file {} failed: {}", samples_path_.string(), std::strerror(errno)));
  }
  if (!origins.empty()) {
    origins_.write(origins.data(), std::streamsize(origins.size()));
    origins_.flush();
    if (!origins_) throw std::runtime_error(fmt::format("writing the origins file {} failed: {}", origins_path_.string(), std::strerror(errno)));
  }
}

void SampleRecorder::write_rounds(const std::vector<GivenRound>& rounds) const {
  if (!rounds_path_.empty()) write_file_atomically(rounds_path_, to_json(rounds).dump(2) + "\n");
}

void SampleRecorder::close() {
  if (samples_.is_open()) samples_.close();
  if (origins_.is_open()) origins_.close();
}

}  // namespace pnlidar::plugins
