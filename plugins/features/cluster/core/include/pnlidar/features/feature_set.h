#pragma once

// Which of the cluster features f1..f10 (Yan et al. 2020, Table 1) a feature row holds, and
// where each sits in the row. Framework-free.
//
// A set is stored as the numbers it contains, so the canonical order is by number whatever
// order the names were given in: {f9, f1} and {f1, f9} are the same set and the same row.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pnlidar::features {

inline constexpr int kFeatureCount = 10;  // f1..f10

// Values per feature, index k-1 for fk (Table 1).
inline constexpr std::array<std::uint32_t, kFeatureCount> kFeatureDimension = {1, 1, 6, 6, 9, 98, 45, 20, 27, 10};

// Bumped whenever the definition of any feature changes: a model trained on rows of one
// version must never be fed rows of another.
inline constexpr std::string_view kSignaturePrefix = "pnlidar.features/1:";

// "f1".."f10", or empty for a number outside 1..10.
std::string_view feature_name(int number);

struct FeatureSlot {
  std::string_view name;  // "f3"
  std::uint32_t offset = 0;
  std::uint32_t size = 0;
};

class FeatureSet {
 public:
  FeatureSet() = default;  // empty

  // Every problem with a list of names: unknown names, names given twice, an empty list.
  // Each message names the offending entry.
  static std::vector<std::string> problems(std::span<const std::string> names);
  // The set of `names`; throws std::invalid_argument with every problem when there is one.
  static FeatureSet parse(std::span<const std::string> names);
  // f1, f2, f3, f4, f8, f9, f10: the paper's classifier (Sec. 5.1), 71 values.
  static FeatureSet paper();
  // f1..f10, 223 values.
  static FeatureSet all();

  bool has(int number) const { return number >= 1 && number <= kFeatureCount && (mask_ >> (number - 1)) & 1u; }
  bool empty() const { return mask_ == 0; }
  std::uint32_t dimension() const { return dimension_; }
  // Offset of fk in a row; only meaningful when has(k).
  std::uint32_t offset(int number) const { return offset_[std::size_t(number - 1)]; }
  // The features present, in canonical order.
  std::vector<FeatureSlot> layout() const;
  std::vector<std::string> names() const;
  // "pnlidar.features/1:f1,f2,f3,f4,f8,f9,f10".
  std::string signature() const;

  bool operator==(const FeatureSet& o) const { return mask_ == o.mask_; }

 private:
  void add(int number);

  std::uint16_t mask_ = 0;
  std::uint32_t dimension_ = 0;
  std::array<std::uint32_t, kFeatureCount> offset_{};
};

}  // namespace pnlidar::features
