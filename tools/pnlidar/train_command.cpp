// `pnlidar train`: a classifier trained on a sample file, like svm-train. The command is a
// one-stage pipeline made on the fly and run for no frames: the classifier trains at open and
// saves its model, and `run` writes metrics.json and run.json, with the same validation,
// messages and plugins as any pipeline.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "pnlidar/registry.h"

namespace pnlidar::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kStage = "classify";

// Every loaded stage type that can train from a sample file and classify feature rows.
std::vector<std::string> classifier_types(const StageRegistry& registry) {
  std::vector<std::string> out;
  for (const StageTypeInfo* t : registry.types())
    if (t->contract.category_value() == Category::Classifier && t->contract.find_input("features") &&
        t->contract.find_param("training_samples"))
      out.push_back(t->type);
  return out;
}

// "svm" -> "classifiers.svm"; a full type as it is. Empty (and a message) when no such classifier.
std::string resolve_classifier(const std::string& name, const CommonOptions& common) {
  StageRegistry registry;
  registry.load_default_plugins();
  for (const auto& p : common.plugin_paths) registry.load_path(p, SourceLocation{"--plugin-path", 0, 0});
  const std::string type = name.find('.') == std::string::npos ? "classifiers." + name : name;
  const std::vector<std::string> known = classifier_types(registry);
  if (std::find(known.begin(), known.end(), type) != known.end()) return type;
  std::vector<std::string> short_names;
  for (const auto& k : known) short_names.push_back(k.rfind("classifiers.", 0) == 0 ? k.substr(12) : k);
  std::string hint = did_you_mean(name, short_names);
  if (hint.empty()) hint = did_you_mean(name, known);
  const std::string why = registry.find(type) ? fmt::format("'{}' is not a classifier that trains from samples", type)
                                              : fmt::format("no classifier '{}'", name);
  std::fprintf(stderr, "pnlidar train: %s%s (classifiers here: %s)\n", why.c_str(),
               hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint).c_str(),
               fmt::format("{}", fmt::join(short_names, ", ")).c_str());
  return "";
}

// A JSON string is a YAML double-quoted scalar: paths with any character go in safely.
std::string yaml_string(const std::string& s) { return nlohmann::json(s).dump(); }

std::string train_pipeline(const std::string& type, const fs::path& samples) {
  return fmt::format(R"(schema: pnlidar.pipeline/v1
name: train
inputs: [features]
stages:
  - name: {}
    type: {}
    inputs: {{features: features}}
    params: {{training_samples: {}}}
)",
                     kStage, type, yaml_string(samples.string()));
}

// "C=4" is short for "classify.C=4".
std::vector<std::string> stage_sets(const std::vector<std::string>& sets) {
  std::vector<std::string> out;
  for (const auto& s : sets) {
    const std::size_t eq = s.find('=');
    out.push_back(s.substr(0, eq).find('.') == std::string::npos ? fmt::format("{}.{}", kStage, s) : s);
  }
  return out;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

void print_summary(const TrainOptions& o, const std::string& type, const nlohmann::json& metrics) {
  const nlohmann::json round = metrics.value("rounds", nlohmann::json::array()).empty()
                                   ? nlohmann::json::object()
                                   : metrics["rounds"][0];
  const fs::path model = fs::absolute(o.output / "models" / kStage / "latest.json");
  const nlohmann::json file = read_json(model);
  std::cout << fmt::format("{}: {} samples ({} positives, {} negatives)", o.samples.string(),
                           round.value("available_positives", 0) + round.value("available_negatives", 0),
                           round.value("available_positives", 0), round.value("available_negatives", 0));
  if (file.is_object())
    std::cout << fmt::format(", features '{}' (dimension {})", file.value("signature", "?"), file.value("dimension", 0));
  std::cout << fmt::format("\n{} trained on {} positives and {} negatives (balance {}) in {:.1f} ms",
                           metrics.value("family", "?"), round.value("positives", 0), round.value("negatives", 0),
                           round.value("balance", "?"), round.value("train_ms", 0.0));
  if (round.contains("support_vectors"))
    std::cout << fmt::format(": {} support vectors, C {:g}, gamma {:g}", round["support_vectors"].get<long>(),
                             round.value("C", 0.0), round.value("gamma", 0.0));
  if (round.contains("trees")) std::cout << fmt::format(": {} trees", round["trees"].get<long>());
  if (round.contains("cv_accuracy"))
    std::cout << fmt::format(" (grid search: cross-validation accuracy {:.3f})", round["cv_accuracy"].get<double>());
  std::cout << "\n";
  if (file.is_object()) {
    std::cout << fmt::format("model: {} (and round_0.json beside it)\n", model.string());
    std::cout << fmt::format("use it: pnlidar run <pipeline.yaml> --set {}.model={}\n"
                             "        (in a pipeline whose stage '{}' is a {})\n",
                             kStage, model.string(), kStage, type);
  } else {
    std::cout << "no model file was written (save_models is false)\n";
  }
  std::cout << fmt::format("wrote {}/metrics.json and {}/run.json\n", o.output.string(), o.output.string());
}

}  // namespace

int train(const CommonOptions& common, const TrainOptions& o) {
  std::error_code ec;
  if (!fs::is_regular_file(o.samples, ec)) {
    std::fprintf(stderr, "pnlidar train: %s: no such sample file\n", o.samples.string().c_str());
    return kExitConfig;
  }
  const fs::path sidecar = o.samples.string() + ".json";  // the name pnlidar::sample_files gives it
  if (!fs::is_regular_file(sidecar, ec)) {
    std::fprintf(stderr,
                 "pnlidar train: %s: no sidecar %s beside it, the JSON {\"signature\", \"dimension\"} that says "
                 "which features the rows are (sinks.samples and learning.batch write it with their file)\n",
                 o.samples.string().c_str(), sidecar.string().c_str());
    return kExitConfig;
  }
  const std::string type = resolve_classifier(o.classifier, common);
  if (type.empty()) return kExitConfig;

  RunOptions run;
  run.pipeline = "pnlidar train";  // names the generated pipeline in messages
  run.pipeline_text = train_pipeline(type, fs::absolute(o.samples));
  run.sets = stage_sets(o.sets);
  run.output = o.output;
  run.frames = 0;  // the classifier trains at open; no frame is needed
  run.quiet = true;
  if (int code = run_pipeline(common, run); code != kExitOk) return code;

  const nlohmann::json metrics = read_json(o.output / "metrics.json");
  if (!metrics.is_object() || !metrics.contains(kStage)) {
    std::fprintf(stderr, "pnlidar train: %s/metrics.json has no entry '%s'\n", o.output.string().c_str(), kStage);
    return kExitRuntime;
  }
  if (!o.quiet) print_summary(o, type, metrics[kStage]);
  return kExitOk;
}

}  // namespace pnlidar::cli
