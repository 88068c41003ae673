// Model files (pnlidar.model/v1 JSON) of both classifier families: the shared header and
// scaling, the SVM's support vectors, the random forest's OpenCV text; an accepted model
// must then predict.

#include <cmath>

#include "pnlidar/classifiers/dense_rbf_svm.h"
#include "pnlidar/classifiers/random_forest.h"
#include "fuzz_support.h"
#include "pnlidar/classify/model_file.h"

namespace classify = pnlidar::classify;

namespace {

void require_probabilities(const std::vector<float>& p) {
  for (float v : p)
    if (!(v >= 0.0f && v <= 1.0f)) pnlidar::fuzz::fail("a prediction outside [0, 1]");
}

void load_svm(const classify::ParsedModelFile& parsed) {
  const auto svm = classify::DenseRbfSvm::from_json(parsed.payload, classify::ModelFileReader("fuzz.json"),
                                                    parsed.header.dimension);
  const std::vector<float> row(parsed.header.dimension, 0.5f);
  std::vector<float> p(1);
  classify::DenseRbfSvm::Workspace ws;
  svm.predict(row, p, ws);
  require_probabilities(p);
}

void load_forest(const classify::ParsedModelFile& parsed) {
  const auto text = parsed.payload.find("opencv_yaml");
  if (text == parsed.payload.end() || !text->is_string()) return;
  try {
    const auto forest = classify::RandomForest::from_text(text->get<std::string>(), parsed.header.dimension);
    const std::vector<float> row(parsed.header.dimension, 0.5f);
    std::vector<float> p(1);
    forest.predict(row, p);
    require_probabilities(p);
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = pnlidar::fuzz::as_text(data, size);
  try {
    load_svm(classify::parse_model_file(text, "fuzz.json", "svm"));
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, "fuzz.json");
  }
  try {
    load_forest(classify::parse_model_file(text, "fuzz.json", "random_trees"));
  } catch (const std::exception& e) {
    pnlidar::fuzz::require_named(e, "fuzz.json");
  }
  return 0;
}
