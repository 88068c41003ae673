#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/features/feature_set.h"

namespace pnlidar::features {
namespace {

using ::testing::HasSubstr;
using Names = std::vector<std::string>;

std::string parse_error(const Names& names) {
  try {
    FeatureSet::parse(names);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(FeatureSet, EachFeatureHasItsTable1Dimension) {
  const std::uint32_t expected[] = {1, 1, 6, 6, 9, 98, 45, 20, 27, 10};
  for (int k = 1; k <= 10; ++k) {
    const FeatureSet s = FeatureSet::parse(Names{"f" + std::to_string(k)});
    EXPECT_EQ(s.dimension(), expected[k - 1]) << "f" << k;
    ASSERT_EQ(s.layout().size(), 1u);
    EXPECT_EQ(s.layout()[0].offset, 0u);
  }
  EXPECT_EQ(FeatureSet::all().dimension(), 223u);
}

TEST(FeatureSet, ThePapersSetHas71ValuesInCanonicalOrder) {
  const FeatureSet s = FeatureSet::paper();
  EXPECT_EQ(s.dimension(), 71u);
  EXPECT_EQ(s.signature(), "pnlidar.features/1:f1,f2,f3,f4,f8,f9,f10");
  const auto layout = s.layout();
  ASSERT_EQ(layout.size(), 7u);
  const std::pair<const char*, std::uint32_t> expected[] = {{"f1", 0},  {"f2", 1},  {"f3", 2}, {"f4", 8},
                                                            {"f8", 14}, {"f9", 34}, {"f10", 61}};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(layout[i].name, expected[i].first);
    EXPECT_EQ(layout[i].offset, expected[i].second) << expected[i].first;
  }
  EXPECT_FALSE(s.has(5) || s.has(6) || s.has(7));
  EXPECT_EQ(s, FeatureSet::parse(Names{"f1", "f2", "f3", "f4", "f8", "f9", "f10"}));
}

TEST(FeatureSet, OrderOfTheNamesDoesNotMatter) {
  const FeatureSet a = FeatureSet::parse(Names{"f10", "f1", "f9"});
  const FeatureSet b = FeatureSet::parse(Names{"f1", "f9", "f10"});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.signature(), "pnlidar.features/1:f1,f9,f10");
  EXPECT_EQ(a.names(), (Names{"f1", "f9", "f10"}));
  EXPECT_EQ(a.dimension(), 38u);
  EXPECT_EQ(a.offset(1), 0u);
  EXPECT_EQ(a.offset(9), 1u);
  EXPECT_EQ(a.offset(10), 28u);
}

TEST(FeatureSet, OffsetsTileTheRowWithoutGaps) {
  const auto layout = FeatureSet::all().layout();
  std::uint32_t next = 0;
  for (const auto& slot : layout) {
    EXPECT_EQ(slot.offset, next) << slot.name;
    next += slot.size;
  }
  EXPECT_EQ(next, 223u);
}

TEST(FeatureSet, BadNamesAreErrorsNamingThem) {
  EXPECT_THAT(parse_error(Names{"f1", "f11"}), HasSubstr("unknown feature 'f11'"));
  EXPECT_THAT(parse_error(Names{"F3"}), HasSubstr("unknown feature 'F3'"));
  EXPECT_THAT(parse_error(Names{"f3", "f4", "f3"}), HasSubstr("entry 2: feature 'f3' is listed twice"));
  EXPECT_THAT(parse_error(Names{}), HasSubstr("empty"));
}

TEST(FeatureSet, EveryProblemIsReportedAtOnce) {
  const auto problems = FeatureSet::problems(Names{"f2", "g7", "f2", "f0"});
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_THAT(problems[0], HasSubstr("'g7'"));
  EXPECT_THAT(problems[1], HasSubstr("'f2' is listed twice"));
  EXPECT_THAT(problems[2], HasSubstr("'f0'"));
  EXPECT_TRUE(FeatureSet::problems(Names{"f5", "f6", "f7"}).empty());
}

}  // namespace
}  // namespace pnlidar::features
