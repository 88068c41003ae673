// FeatureSetDescription: the one place a feature-set announcement is checked.

#include <gtest/gtest.h>

#include "pnlidar/types/feature_set.h"

namespace pnlidar::test {
namespace {

std::string problem_of(const nlohmann::json& j) {
  try {
    (void)FeatureSetDescription::from_json(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FeatureSetDescription, RoundTripsThroughItsJsonForm) {
  const FeatureSetDescription d{"pnlidar.features/1:f1,f3", 4, {{"f1", 0, 1}, {"f3", 1, 3}}};
  const FeatureSetDescription back = FeatureSetDescription::from_json(d.to_json());
  EXPECT_EQ(back.signature, d.signature);
  EXPECT_EQ(back.dimension, 4u);
  EXPECT_EQ(back.names(), (std::vector<std::string>{"f1", "f3"}));
  EXPECT_EQ(back.layout[1].offset, 1u);
  EXPECT_TRUE(back.same_set(d));
  EXPECT_FALSE(back.same_set(FeatureSetDescription{d.signature, 5, {}}));
  // Without a layout the JSON has none, and reads back as none.
  const FeatureSetDescription bare{"x/1", 2, {}};
  EXPECT_FALSE(bare.to_json().contains("layout"));
  EXPECT_TRUE(FeatureSetDescription::from_json(bare.to_json()).layout.empty());
}

TEST(FeatureSetDescription, SaysWhatIsWrongWithAnAnnouncement) {
  EXPECT_EQ(problem_of(nlohmann::json::array()), "a feature set is described by {signature, dimension, layout}");
  EXPECT_EQ(problem_of({{"signature", ""}, {"dimension", 2}}), "'signature' must be a non-empty string");
  EXPECT_EQ(problem_of({{"signature", 3}, {"dimension", 2}}), "'signature' must be a non-empty string");
  EXPECT_EQ(problem_of({{"signature", "s"}}), "'dimension' must be an integer");
  EXPECT_EQ(problem_of({{"signature", "s"}, {"dimension", 0}}), "'dimension' = 0; must be at least 1");
  EXPECT_EQ(problem_of({{"signature", "s"}, {"dimension", 2}, {"layout", "f1"}}),
            "'layout' must be a list of {name, offset, size}");
  const nlohmann::json gap = {{"signature", "s"}, {"dimension", 3},
                              {"layout", {{{"name", "a"}, {"offset", 0}, {"size", 1}}, {{"name", "b"}, {"offset", 2}, {"size", 1}}}}};
  EXPECT_EQ(problem_of(gap), "layout[1]: 'b' starts at 2; the parts before it end at 1");
  const nlohmann::json short_layout = {{"signature", "s"}, {"dimension", 3},
                                       {"layout", {{{"name", "a"}, {"offset", 0}, {"size", 2}}}}};
  EXPECT_EQ(problem_of(short_layout), "the layout covers 2 values of the dimension 3");
  const nlohmann::json unnamed = {{"signature", "s"}, {"dimension", 1}, {"layout", {{{"offset", 0}, {"size", 1}}}}};
  EXPECT_EQ(problem_of(unnamed), "layout[0]: a part needs a name");
}

TEST(FeatureSetDescription, OnlyAnAnnouncementWithASignatureIsMeantAsOne) {
  EXPECT_FALSE(FeatureSetDescription::announced_in(nlohmann::json()));
  EXPECT_FALSE(FeatureSetDescription::announced_in({{"segments", {{0, 10, 1}}}}));
  EXPECT_TRUE(FeatureSetDescription::announced_in({{"signature", 1}}));
}

}  // namespace
}  // namespace pnlidar::test
