#include "learning_state.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pnlidar::eval {

namespace {

constexpr const char* kFormat = "pnlidar.learning_state/v1";

// Every count of a tally, by name: one list for writing and reading.
template <class Tally, class F>
void each_count(Tally& t, F&& f) {
  f("frames", t.frames), f("clusters", t.clusters), f("humans", t.humans), f("ambiguous", t.ambiguous);
  f("alpha", t.alpha), f("beta", t.beta), f("p_samples", t.p_samples), f("n_samples", t.n_samples);
  f("p_true", t.p_true), f("p_false", t.p_false), f("n_true", t.n_true), f("n_false", t.n_false);
  f("p_corrections", t.p_corrections), f("n_corrections", t.n_corrections);
  f("ambiguous_samples", t.ambiguous_samples), f("forgotten", t.forgotten), f("no_cluster", t.no_cluster);
  f("row_mismatch", t.row_mismatch);
}

double number_or_nan(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json record_json(const RoundRecord& r) {
  nlohmann::json tally = nlohmann::json::object();
  each_count(r.tally, [&](const char* name, const std::uint64_t& v) { tally[name] = v; });
  tally["from_sequence"] = r.tally.from_sequence ? nlohmann::json(*r.tally.from_sequence) : nlohmann::json(nullptr);
  nlohmann::json j = {{"tally", tally}};
  if (r.training)
    j["training"] = {{"positives", r.training->positives}, {"negatives", r.training->negatives},
                     {"sequence", r.training->sequence}};
  if (r.model)
    j["model"] = {{"family", r.model->family}, {"positives", r.model->positives}, {"negatives", r.model->negatives}};
  if (r.gate)
    j["gate"] = {{"accepted", r.gate->accepted}, {"reason", r.gate->reason},
                 {"score_old", finite_or_null(r.gate->score_old)}, {"score_new", finite_or_null(r.gate->score_new)}};
  return j;
}

RoundRecord parse_record(const nlohmann::json& j) {
  RoundRecord r;
  const nlohmann::json& tally = j.at("tally");
  each_count(r.tally, [&](const char* name, std::uint64_t& v) { v = tally.at(name).get<std::uint64_t>(); });
  if (!tally.at("from_sequence").is_null()) r.tally.from_sequence = tally["from_sequence"].get<std::uint64_t>();
  if (j.contains("training"))
    r.training = TrainingFacts{j["training"].at("positives").get<std::uint64_t>(),
                               j["training"].at("negatives").get<std::uint64_t>(),
                               j["training"].at("sequence").get<std::uint64_t>()};
  if (j.contains("model"))
    r.model = ModelFacts{j["model"].at("family").get<std::string>(), j["model"].at("positives").get<std::uint64_t>(),
                         j["model"].at("negatives").get<std::uint64_t>()};
  if (j.contains("gate"))
    r.gate = GateFacts{j["gate"].at("accepted").get<bool>(), j["gate"].at("reason").get<std::string>(),
                       number_or_nan(j["gate"].at("score_old")), number_or_nan(j["gate"].at("score_new"))};
  return r;
}

}  // namespace

nlohmann::json state_json(std::uint64_t until, const std::map<std::int64_t, RoundRecord>& rounds) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [round, r] : rounds) {
    nlohmann::json j = record_json(r);
    j["round"] = round;
    list.push_back(std::move(j));
  }
  return {{"format", kFormat}, {"until", until}, {"rounds", list}};
}

LearningState parse_state(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw std::runtime_error(where + ": not a learning state file (format '" + std::string(kFormat) + "')");
  LearningState s;
  try {
    s.until = j.at("until").get<std::uint64_t>();
    for (const nlohmann::json& r : j.at("rounds")) s.rounds[r.at("round").get<std::int64_t>()] = parse_record(r);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  return s;
}

}  // namespace pnlidar::eval
