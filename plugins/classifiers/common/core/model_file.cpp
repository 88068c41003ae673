#include "pnlidar/classify/model_file.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace pnlidar::classify {

namespace {

nlohmann::json doubles_json(const std::vector<double>& v) { return nlohmann::json(v); }

std::string shown(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 40) + "..." : s;
}

}  // namespace

nlohmann::json model_file_json(const ModelHeader& h, nlohmann::json payload) {
  nlohmann::json j = nlohmann::json::object();
  j["format"] = std::string(kModelFormat);
  j["family"] = h.family;
  j["signature"] = h.signature;
  j["dimension"] = h.dimension;
  j["round"] = h.round;
  j["positives"] = h.positives;
  j["negatives"] = h.negatives;
  j["training"] = h.training;
  j["scaling"] = {{"min", doubles_json(h.scaling.min())}, {"max", doubles_json(h.scaling.max())}};
  j[h.family] = std::move(payload);
  return j;
}

void ModelFileReader::fail(const std::string& message) const {
  throw std::runtime_error("model file '" + file_ + "': " + message);
}

const nlohmann::json& ModelFileReader::member(const nlohmann::json& object, std::string_view key,
                                              const std::string& where) const {
  if (!object.is_object()) fail(where + " is not a JSON object");
  auto it = object.find(key);
  if (it == object.end()) fail(where + " has no \"" + std::string(key) + "\"");
  return *it;
}

double ModelFileReader::number(const nlohmann::json& value, const std::string& what) const {
  if (value.is_null()) fail(what + " is null, not a finite number (NaN and infinity are written as null)");
  if (!value.is_number()) fail(what + " is " + shown(value) + ", not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(what + " is not a finite number");
  return v;
}

std::int64_t ModelFileReader::integer(const nlohmann::json& value, const std::string& what) const {
  if (!value.is_number_integer()) fail(what + " is " + shown(value) + ", not an integer");
  return value.get<std::int64_t>();
}

std::vector<double> ModelFileReader::numbers(const nlohmann::json& value, const std::string& what,
                                             std::size_t size) const {
  if (!value.is_array()) fail(what + " is not an array");
  if (value.size() != size)
    fail(what + " has " + std::to_string(value.size()) + " values, but the model needs " + std::to_string(size));
  std::vector<double> out(size);
  for (std::size_t i = 0; i < size; ++i) out[i] = number(value[i], what + "[" + std::to_string(i) + "]");
  return out;
}

ParsedModelFile parse_model_file(std::string_view text, const std::string& file, std::string_view expected_family) {
  ModelFileReader r(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    r.fail("not valid JSON (truncated or corrupt?): parse error at byte " + std::to_string(e.byte) + " of " +
           std::to_string(text.size()) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406: a number too large for a double, such as 1e999.
    r.fail(std::string("not a finite number somewhere in it: ") + e.what());
  }
  if (!j.is_object()) r.fail("not a model: the top level is not a JSON object");
  auto format = j.find("format");
  if (format == j.end()) r.fail("not a model: no \"format\" tag (expected \"" + std::string(kModelFormat) + "\")");
  if (!format->is_string() || format->get<std::string>() != kModelFormat)
    r.fail("format is " + shown(*format) + ", expected \"" + std::string(kModelFormat) + "\"");
  const auto& family = r.member(j, "family", "the model");
  if (!family.is_string()) r.fail("family is " + shown(family) + ", not a string");
  ParsedModelFile out;
  ModelHeader& h = out.header;
  h.family = family.get<std::string>();
  if (h.family != expected_family)
    r.fail("this is a " + h.family + " model; use classifiers." + h.family + " (this stage reads " +
           std::string(expected_family) + " models)");
  const auto& signature = r.member(j, "signature", "the model");
  if (!signature.is_string() || signature.get<std::string>().empty())
    r.fail("signature is " + shown(signature) + ", not a non-empty string");
  h.signature = signature.get<std::string>();
  const std::int64_t dimension = r.integer(r.member(j, "dimension", "the model"), "dimension");
  if (dimension < 1 || dimension > 1000000) r.fail("dimension " + std::to_string(dimension) + " is not in [1, 1000000]");
  h.dimension = std::uint32_t(dimension);
  h.round = r.integer(r.member(j, "round", "the model"), "round");
  const std::int64_t pos = r.integer(r.member(j, "positives", "the model"), "positives");
  const std::int64_t neg = r.integer(r.member(j, "negatives", "the model"), "negatives");
  if (pos < 0 || neg < 0) r.fail("positives and negatives must not be negative");
  h.positives = std::uint64_t(pos);
  h.negatives = std::uint64_t(neg);
  if (auto t = j.find("training"); t != j.end()) {
    if (!t->is_object()) r.fail("training is not a JSON object");
    h.training = *t;
  }
  const auto& scaling = r.member(j, "scaling", "the model");
  auto lo = r.numbers(r.member(scaling, "min", "scaling"), "scaling.min", h.dimension);
  auto hi = r.numbers(r.member(scaling, "max", "scaling"), "scaling.max", h.dimension);
  try {
    h.scaling = MinMaxScaling(std::move(lo), std::move(hi));
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  out.payload = r.member(j, h.family, "the model");
  if (!out.payload.is_object()) r.fail("\"" + h.family + "\" is not a JSON object");
  return out;
}

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::string(what) + " '" + path.string() + "': cannot be opened");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(std::string(what) + " '" + path.string() + "': read error");
  return text;
}

ParsedModelFile read_model_file(const std::filesystem::path& path, std::string_view expected_family) {
  return parse_model_file(read_text_file(path, "model file"), path.string(), expected_family);
}

}  // namespace pnlidar::classify
