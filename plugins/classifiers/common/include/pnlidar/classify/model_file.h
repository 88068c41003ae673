#pragma once

// The model file every classifier family writes and reads: one JSON object,
//   {"format": "pnlidar.model/v1", "family": "svm", "signature", "dimension", "round",
//    "positives", "negatives", "training": {...}, "scaling": {"min": [...], "max": [...]},
//    "<family>": {...the family's own payload...}}
// Reading checks everything the families share and refuses, naming the file, whatever is
// wrong. Framework-free.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "pnlidar/classify/feature_scaling.h"

namespace pnlidar::classify {

inline constexpr std::string_view kModelFormat = "pnlidar.model/v1";

struct ModelHeader {
  std::string family;
  std::string signature;        // feature signature the model was trained on
  std::uint32_t dimension = 0;  // features per row
  std::int64_t round = 0;
  std::uint64_t positives = 0, negatives = 0;
  nlohmann::json training = nlohmann::json::object();
  MinMaxScaling scaling;
};

// The file's JSON: the header, its scaling, and `payload` under the family's name.
nlohmann::json model_file_json(const ModelHeader& header, nlohmann::json payload);

struct ParsedModelFile {
  ModelHeader header;
  nlohmann::json payload;  // the object under the family's name
};

// Parses a model file's text. `file` names it in every message. Refuses: text that is not
// JSON or is cut short (with the byte offset of the parse error), a missing or other
// format tag, a model of another family ("this is a random_trees model; use
// classifiers.random_trees"), a dimension that disagrees with the scaling arrays, and any
// missing, null or non-finite number.
ParsedModelFile parse_model_file(std::string_view text, const std::string& file, std::string_view expected_family);
// The same from a file on disk (a file that cannot be read is refused too).
ParsedModelFile read_model_file(const std::filesystem::path& path, std::string_view expected_family);

// Checked access to a model file's values: every failure throws std::runtime_error
// "model file '<file>': <what>: ...". For the families' own payloads.
class ModelFileReader {
 public:
  explicit ModelFileReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  const nlohmann::json& member(const nlohmann::json& object, std::string_view key, const std::string& where) const;
  double number(const nlohmann::json& value, const std::string& what) const;
  std::int64_t integer(const nlohmann::json& value, const std::string& what) const;
  // An array of exactly `size` finite numbers.
  std::vector<double> numbers(const nlohmann::json& value, const std::string& what, std::size_t size) const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string file_;
};

// The whole of a text file; throws std::runtime_error naming it when it cannot be read.
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace pnlidar::classify
