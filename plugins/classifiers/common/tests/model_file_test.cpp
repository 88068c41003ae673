#include <gtest/gtest.h>

#include "pnlidar/classify/model_file.h"

namespace pnlidar::classify {
namespace {

ModelHeader header() {
  ModelHeader h;
  h.family = "svm";
  h.signature = "sig/1";
  h.dimension = 2;
  h.round = 3;
  h.positives = 10;
  h.negatives = 12;
  h.training = {{"C", 8}};
  h.scaling = MinMaxScaling({0, -1}, {4, 1});
  return h;
}

std::string good_text() { return model_file_json(header(), {{"w", {1, 2}}}).dump(); }

std::string refusal(const std::string& text, std::string_view family = "svm") {
  try {
    parse_model_file(text, "/m/x.json", family);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

void expect_has(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << message;
  EXPECT_EQ(message.rfind("model file '/m/x.json': ", 0), 0u) << message;
}

TEST(ModelFile, RoundTripsTheHeaderAndPayload) {
  const ParsedModelFile m = parse_model_file(good_text(), "x", "svm");
  EXPECT_EQ(m.header.family, "svm");
  EXPECT_EQ(m.header.signature, "sig/1");
  EXPECT_EQ(m.header.dimension, 2u);
  EXPECT_EQ(m.header.round, 3);
  EXPECT_EQ(m.header.positives, 10u);
  EXPECT_EQ(m.header.negatives, 12u);
  EXPECT_EQ(m.header.training["C"], 8);
  EXPECT_EQ(m.header.scaling.min(), (std::vector<double>{0, -1}));
  EXPECT_EQ(m.header.scaling.max(), (std::vector<double>{4, 1}));
  EXPECT_EQ(m.payload["w"], nlohmann::json({1, 2}));
}

TEST(ModelFile, RefusesTruncatedTextWithTheByteOffset) {
  const std::string text = good_text();
  const std::string cut = text.substr(0, text.size() / 2);
  const std::string m = refusal(cut);
  expect_has(m, "not valid JSON");
  expect_has(m, "at byte " + std::to_string(cut.size() + 1) + " of " + std::to_string(cut.size()));
  expect_has(refusal("garbage"), "parse error at byte 1");
  expect_has(refusal(""), "not valid JSON");
}

TEST(ModelFile, RefusesAMissingOrWrongFormatTag) {
  nlohmann::json j = nlohmann::json::parse(good_text());
  j["format"] = "pnlidar.model/v0";
  expect_has(refusal(j.dump()), "format is \"pnlidar.model/v0\", expected \"pnlidar.model/v1\"");
  j.erase("format");
  expect_has(refusal(j.dump()), "no \"format\" tag");
  expect_has(refusal("[1, 2]"), "not a JSON object");
}

TEST(ModelFile, RefusesAModelOfAnotherFamilyNamingTheStageToUse) {
  nlohmann::json j = nlohmann::json::parse(good_text());
  j["family"] = "random_trees";
  j["random_trees"] = nlohmann::json::object();
  expect_has(refusal(j.dump()), "this is a random_trees model; use classifiers.random_trees");
}

TEST(ModelFile, RefusesADimensionThatDisagreesWithItsArrays) {
  nlohmann::json j = nlohmann::json::parse(good_text());
  j["dimension"] = 3;
  expect_has(refusal(j.dump()), "scaling.min has 2 values, but the model needs 3");
  j = nlohmann::json::parse(good_text());
  j["scaling"]["max"] = {1};
  expect_has(refusal(j.dump()), "scaling.max has 1 values, but the model needs 2");
  j["dimension"] = 0;
  expect_has(refusal(j.dump()), "dimension 0 is not in [1, 1000000]");
}

TEST(ModelFile, RefusesNonFiniteNumbers) {
  nlohmann::json j = nlohmann::json::parse(good_text());
  j["scaling"]["min"][1] = nullptr;  // how a NaN or an infinity is written
  expect_has(refusal(j.dump()), "scaling.min[1] is null, not a finite number");
  std::string text = good_text();
  const std::string key = "\"max\":[4.0,";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, key.size(), "\"max\":[1e999,");
  expect_has(refusal(text), "not a finite number somewhere in it");
  expect_has(refusal(text), "1e999");
  j = nlohmann::json::parse(good_text());
  j["scaling"]["min"][0] = "0";
  expect_has(refusal(j.dump()), "scaling.min[0] is \"0\", not a number");
}

TEST(ModelFile, RefusesMissingFieldsAndBadRanges) {
  for (const char* key : {"signature", "dimension", "round", "positives", "negatives", "scaling", "svm"}) {
    nlohmann::json j = nlohmann::json::parse(good_text());
    j.erase(key);
    expect_has(refusal(j.dump()), std::string("has no \"") + key + "\"");
  }
  nlohmann::json j = nlohmann::json::parse(good_text());
  j["scaling"]["min"][0] = 5;  // above its max of 4
  expect_has(refusal(j.dump()), "attribute 0 has min");
  j = nlohmann::json::parse(good_text());
  j["signature"] = "";
  expect_has(refusal(j.dump()), "signature is \"\", not a non-empty string");
}

TEST(ModelFile, AFileThatCannotBeReadIsNamed) {
  try {
    read_model_file("/nonexistent/model.json", "svm");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "model file '/nonexistent/model.json': cannot be opened");
  }
}

}  // namespace
}  // namespace pnlidar::classify
