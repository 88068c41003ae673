#include "person_evidence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pnlidar::tracking {

std::vector<PersonRules::Problem> PersonRules::problems() const {
  std::vector<Problem> out;
  if (!(probability_floor > 0 && probability_floor < 0.5))
    out.push_back({"person_probability_floor", "must be in (0, 0.5)"});
  if (!(max_evidence > 0)) out.push_back({"person_max_evidence", "must be > 0"});
  if (!(release < confirm))
    out.push_back({"person_release", "must be below person_confirm, or a person would be given up as soon as made"});
  // Otherwise the clamp keeps L below the threshold for ever and nothing is ever a person.
  if (!(confirm <= max_evidence))
    out.push_back({"person_confirm", "must not exceed person_max_evidence, or no track could ever reach it"});
  if (!(release > -max_evidence))
    out.push_back({"person_release", "must be above -person_max_evidence, or no person could ever be given up"});
  return out;
}

PersonEvidence::PersonEvidence(PersonRules rules) : rules_(rules) {
  if (auto problems = rules_.problems(); !problems.empty()) {
    std::string all = "person rules:";
    for (const auto& p : problems) all += " " + p.field + ": " + p.message + ";";
    throw std::invalid_argument(all);
  }
}

bool PersonEvidence::vote(std::int64_t id, double probability) {
  if (std::isnan(probability)) return false;
  const double p = std::clamp(probability, rules_.probability_floor, 1.0 - rules_.probability_floor);
  PersonState& s = tracks_[id];
  s.log_odds = std::clamp(s.log_odds + std::log(p / (1.0 - p)), -rules_.max_evidence, rules_.max_evidence);
  ++s.votes;
  // Hysteresis: between release and confirm the track stays what it was.
  if (!s.person && s.votes >= rules_.min_votes && s.log_odds >= rules_.confirm) s.person = true;
  else if (s.person && s.log_odds < rules_.release) s.person = false;
  s.ever_person = s.ever_person || s.person;
  return true;
}

PersonState PersonEvidence::state(std::int64_t id) const {
  const auto it = tracks_.find(id);
  return it == tracks_.end() ? PersonState{} : it->second;
}

}  // namespace pnlidar::tracking
