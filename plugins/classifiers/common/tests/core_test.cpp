#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "pnlidar/classify/balance.h"
#include "pnlidar/classify/feature_scaling.h"

namespace pnlidar::classify {
namespace {

TEST(MinMaxScaling, MapsTrainingRangeOntoMinusOneToOneExactly) {
  // Two attributes, three rows: ranges [2, 6] and [-1, 3].
  const std::vector<float> rows = {2, 3, 4, -1, 6, 1};
  const MinMaxScaling s = MinMaxScaling::fit(rows, 2);
  EXPECT_EQ(s.min(), (std::vector<double>{2, -1}));
  EXPECT_EQ(s.max(), (std::vector<double>{6, 3}));
  std::vector<float> out(rows.size());
  s.apply(rows, out);
  EXPECT_EQ(out, (std::vector<float>{-1, 1, 0, -1, 1, 0}));
}

TEST(MinMaxScaling, DoesNotClipValuesOutsideTheTrainingRange) {
  const MinMaxScaling s({0.0}, {10.0});
  EXPECT_DOUBLE_EQ(s.apply(0, 20.0), 3.0);
  EXPECT_DOUBLE_EQ(s.apply(0, -5.0), -2.0);
}

TEST(MinMaxScaling, ConstantAttributeMapsToZero) {
  const std::vector<float> rows = {5, 1, 5, 2};
  const MinMaxScaling s = MinMaxScaling::fit(rows, 2);
  std::vector<float> out(4);
  s.apply(std::vector<float>{5, 1, 123, 2}, out);
  EXPECT_EQ(out, (std::vector<float>{0, -1, 0, 1}));
}

TEST(MinMaxScaling, RefusesNonFiniteTrainingValuesNamingRowAndAttribute) {
  const std::vector<float> rows = {1, 2, 3, std::numeric_limits<float>::quiet_NaN()};
  try {
    MinMaxScaling::fit(rows, 2);
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1, attribute 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MinMaxScaling({1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(MinMaxScaling({1.0, 2.0}, {3.0}), std::invalid_argument);
}

std::vector<std::int8_t> labels_of(std::size_t pos, std::size_t neg) {
  std::vector<std::int8_t> l;
  for (std::size_t i = 0; i < pos + neg; ++i) l.push_back(i % 3 == 0 && pos > 0 ? 1 : -1);
  // Exactly `pos` positives, spread out.
  std::size_t have = std::size_t(std::count(l.begin(), l.end(), 1));
  for (std::size_t i = 0; have < pos && i < l.size(); ++i)
    if (l[i] < 0) l[i] = 1, ++have;
  for (std::size_t i = 0; have > pos && i < l.size(); ++i)
    if (l[i] > 0) l[i] = -1, --have;
  return l;
}

TEST(Balance, SubsampleKeepsTheSmallerClassAndAsManyOfTheLarger) {
  const auto labels = labels_of(10, 47);
  const auto rows = balanced_rows(labels, Balance::Subsample, 7);
  ASSERT_EQ(rows.size(), 20u);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_EQ(std::adjacent_find(rows.begin(), rows.end()), rows.end());
  std::size_t pos = 0;
  for (auto r : rows) pos += labels[r] > 0;
  EXPECT_EQ(pos, 10u);
  // Every positive is kept.
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] > 0) EXPECT_TRUE(std::binary_search(rows.begin(), rows.end(), std::uint32_t(i)));
}

TEST(Balance, SeededAndDifferentForAnotherSeed) {
  const auto labels = labels_of(5, 200);
  EXPECT_EQ(balanced_rows(labels, Balance::Subsample, 1), balanced_rows(labels, Balance::Subsample, 1));
  EXPECT_NE(balanced_rows(labels, Balance::Subsample, 1), balanced_rows(labels, Balance::Subsample, 2));
}

TEST(Balance, SubsampleDrawsEveryRowOfTheLargerClassAboutEquallyOften) {
  const auto labels = labels_of(4, 40);
  std::vector<int> hits(labels.size(), 0);
  for (std::uint64_t seed = 0; seed < 2000; ++seed)
    for (auto r : balanced_rows(labels, Balance::Subsample, seed)) ++hits[r];
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] > 0) {
      EXPECT_EQ(hits[i], 2000);
    } else {
      // Expected 2000 * 4/40 = 200 draws each; binomial sd ~ 13.4.
      EXPECT_NEAR(hits[i], 200, 60) << "row " << i;
    }
  }
}

TEST(Balance, NoneKeepsEveryRowAndBadLabelsAreRefused) {
  const auto labels = labels_of(3, 9);
  const auto rows = balanced_rows(labels, Balance::None, 0);
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i], i);
  const std::vector<std::int8_t> bad = {1, 0, -1};
  EXPECT_THROW(balanced_rows(bad, Balance::Subsample, 0), std::invalid_argument);
  EXPECT_EQ(parse_balance("none"), Balance::None);
  EXPECT_THROW(parse_balance("oversample"), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar::classify
