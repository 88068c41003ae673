#include "saved_models.h"

#include <algorithm>
#include <regex>

#include "pnlidar/classify/model_file.h"
#include "pnlidar/executor.h"

namespace pnlidar::classifiers {

std::shared_ptr<ScaledModel> load_model_file(const ClassifierBackend& backend, const std::filesystem::path& file) {
  classify::ParsedModelFile parsed = classify::read_model_file(file, backend.family());
  std::shared_ptr<ScaledModel> m = backend.load(parsed.payload, file.string(), parsed.header.dimension);
  m->set_header(parsed.header);
  return m;
}

std::string ModelSaver::file_text(const ScaledModel& model) { return model.file_json().dump() + "\n"; }

std::string ModelSaver::save(const ScaledModel& model, std::uint64_t order) {
  if (!enabled()) return {};
  const std::string text = file_text(model);
  // The round's own file first: latest.json never names a model that has no round file.
  if (std::string err = save_round(model.round, text); !err.empty()) return err;
  return save_latest(model.round, text, order);
}

std::string ModelSaver::save_round(std::int64_t round, const std::string& text) {
  if (!enabled()) return {};
  try {
    write_file_atomically(dir_ / ("round_" + std::to_string(round) + ".json"), text);
    return {};
  } catch (const std::exception& e) {
    log_.warn("model of round {} not saved: {}", round, e.what());
    return e.what();
  }
}

std::string ModelSaver::save_latest(std::int64_t round, const std::string& text, std::uint64_t order) {
  if (!enabled()) return {};
  try {
    std::lock_guard lock(mutex_);
    if (order >= latest_order_) {
      write_file_atomically(latest_path(), text);
      latest_order_ = order;
    }
    return {};
  } catch (const std::exception& e) {
    log_.warn("model of round {} not saved as {}: {}", round, latest_path().string(), e.what());
    return e.what();
  }
}

std::vector<std::pair<std::int64_t, std::filesystem::path>> ModelSaver::round_files() const {
  std::vector<std::pair<std::int64_t, std::filesystem::path>> out;
  std::error_code ec;
  if (!enabled() || !std::filesystem::is_directory(dir_, ec)) return out;
  static const std::regex saved(R"(round_(-?\d+)\.json)");
  std::smatch match;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && std::regex_match(name, match, saved))
      out.emplace_back(std::stoll(match[1].str()), entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void ModelSaver::remove_earlier_models() const {
  std::error_code ec;
  if (!enabled() || !std::filesystem::is_directory(dir_, ec)) return;
  static const std::regex saved(R"(round_-?\d+\.json|latest\.json)");
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec))
    if (entry.is_regular_file(ec) && std::regex_match(entry.path().filename().string(), saved))
      std::filesystem::remove(entry.path(), ec);
}

}  // namespace pnlidar::classifiers
