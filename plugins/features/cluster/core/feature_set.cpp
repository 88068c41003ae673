#include "pnlidar/features/feature_set.h"

#include <stdexcept>

namespace pnlidar::features {

namespace {

constexpr std::array<std::string_view, kFeatureCount> kNames = {"f1", "f2", "f3", "f4", "f5",
                                                                "f6", "f7", "f8", "f9", "f10"};

// 1..10 for "f1".."f10", 0 for anything else (exact spelling: "F3" and "f03" are unknown).
int number_of(std::string_view name) {
  for (int k = 0; k < kFeatureCount; ++k)
    if (kNames[std::size_t(k)] == name) return k + 1;
  return 0;
}

}  // namespace

std::string_view feature_name(int number) {
  return number >= 1 && number <= kFeatureCount ? kNames[std::size_t(number - 1)] : std::string_view{};
}

std::vector<std::string> FeatureSet::problems(std::span<const std::string> names) {
  std::vector<std::string> out;
  if (names.empty()) out.push_back("the feature set is empty; name at least one of f1..f10");
  std::uint16_t seen = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int k = number_of(names[i]);
    if (k == 0) {
      out.push_back("entry " + std::to_string(i) + ": unknown feature '" + names[i] + "' (features are f1..f10)");
      continue;
    }
    const auto bit = std::uint16_t(1u << (k - 1));
    if (seen & bit) out.push_back("entry " + std::to_string(i) + ": feature '" + names[i] + "' is listed twice");
    seen |= bit;
  }
  return out;
}

FeatureSet FeatureSet::parse(std::span<const std::string> names) {
  const auto issues = problems(names);
  if (!issues.empty()) {
    std::string message = "feature set: " + issues.front();
    for (std::size_t i = 1; i < issues.size(); ++i) message += "; " + issues[i];
    throw std::invalid_argument(message);
  }
  FeatureSet s;
  for (const auto& n : names) s.add(number_of(n));
  return s;
}

FeatureSet FeatureSet::paper() {
  FeatureSet s;
  for (int k : {1, 2, 3, 4, 8, 9, 10}) s.add(k);
  return s;
}

FeatureSet FeatureSet::all() {
  FeatureSet s;
  for (int k = 1; k <= kFeatureCount; ++k) s.add(k);
  return s;
}

void FeatureSet::add(int number) {
  mask_ = std::uint16_t(mask_ | (1u << (number - 1)));
  // Offsets follow the canonical order, so they are recomputed from scratch.
  dimension_ = 0;
  for (int k = 1; k <= kFeatureCount; ++k) {
    if (!has(k)) continue;
    offset_[std::size_t(k - 1)] = dimension_;
    dimension_ += kFeatureDimension[std::size_t(k - 1)];
  }
}

std::vector<FeatureSlot> FeatureSet::layout() const {
  std::vector<FeatureSlot> out;
  for (int k = 1; k <= kFeatureCount; ++k)
    if (has(k)) out.push_back({feature_name(k), offset(k), kFeatureDimension[std::size_t(k - 1)]});
  return out;
}

std::vector<std::string> FeatureSet::names() const {
  std::vector<std::string> out;
  for (int k = 1; k <= kFeatureCount; ++k)
    if (has(k)) out.emplace_back(feature_name(k));
  return out;
}

std::string FeatureSet::signature() const {
  std::string s(kSignaturePrefix);
  bool first = true;
  for (int k = 1; k <= kFeatureCount; ++k) {
    if (!has(k)) continue;
    if (!first) s += ',';
    s += feature_name(k);
    first = false;
  }
  return s;
}

}  // namespace pnlidar::features
