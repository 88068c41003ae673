#include <gtest/gtest.h>

#include <cmath>

#include "pnlidar/scoring/precision_recall.h"
#include "pnlidar/scoring/truth_rules.h"

namespace pnlidar::eval {
namespace {

// A person seen well, 5 m ahead and 0 m to the side, unless the test changes it.
TruthObject person(float x = 5, float y = 0) {
  TruthObject o;
  o.cls = "pedestrian";
  o.box = {{x - 0.25f, y - 0.25f, -0.8f}, {x + 0.25f, y + 0.25f, 0.9f}};
  o.centroid = {x, y, 7.0f};  // z plays no part in the range
  o.visibility = 0;
  o.point_count = 40;
  return o;
}

bool ignored(const TruthObject& o, const TruthRules& rules) { return truth_box(o, rules).value().ignored; }

TEST(TruthRole, HumanClassesFirstThenIgnoredClassesElseOther) {
  TruthRules rules;
  rules.classes = {"pedestrian", "child"};
  rules.ignore_classes = {"group"};
  EXPECT_EQ(truth_role("pedestrian", rules), TruthRole::Human);
  EXPECT_EQ(truth_role("child", rules), TruthRole::Human);
  EXPECT_EQ(truth_role("group", rules), TruthRole::Ignored);
  EXPECT_EQ(truth_role("car", rules), TruthRole::Other);
  EXPECT_EQ(truth_role("Pedestrian", rules), TruthRole::Other);  // names are matched exactly
  rules.ignore_classes.push_back("child");
  EXPECT_EQ(truth_role("child", rules), TruthRole::Human);
}

TEST(TruthBox, KeepsTheBoxAndGivesTheHorizontalRangeOfTheCentroid) {
  const TruthObject o = person(3, 4);
  const std::optional<TruthBox> t = truth_box(o, TruthRules{});
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(t->range_m, 5.0);
  EXPECT_FALSE(t->ignored);
  EXPECT_EQ(t->box.min, o.box.min);
  EXPECT_EQ(t->box.max, o.box.max);
}

TEST(TruthBox, AnObjectOfAnotherClassIsLeftOutAndAnIgnoredClassIsIgnored) {
  TruthObject o = person();
  o.cls = "car";
  EXPECT_FALSE(truth_box(o, TruthRules{}).has_value());
  o.cls = "group";
  o.point_count = 500;
  EXPECT_TRUE(ignored(o, TruthRules{}));
}

TEST(TruthBox, HumansWithTooFewPointsOrSeenTooLittleAreIgnored) {
  TruthRules rules;
  rules.min_points = 5;
  rules.max_visibility = 1;
  TruthObject o = person();
  o.point_count = 5;
  EXPECT_FALSE(ignored(o, rules));
  o.point_count = 4;
  EXPECT_TRUE(ignored(o, rules));
  o.point_count = 5;
  o.visibility = 1;
  EXPECT_FALSE(ignored(o, rules));
  o.visibility = 2;
  EXPECT_TRUE(ignored(o, rules));
  rules.max_visibility = 0;
  o.visibility = 1;
  EXPECT_TRUE(ignored(o, rules));
}

TEST(TruthBox, HumansOutsideTheRangeAreIgnoredAndMaxZeroMeansNoLimit) {
  TruthRules rules;
  rules.min_range_m = 5;
  rules.max_range_m = 10;
  EXPECT_TRUE(ignored(person(3, 3.9f), rules));  // 4.93 m
  EXPECT_FALSE(ignored(person(3, 4), rules));    // 5 m: the bounds are inside
  EXPECT_FALSE(ignored(person(6, 8), rules));    // 10 m
  EXPECT_TRUE(ignored(person(6, 8.1f), rules));  // 10.08 m
  rules.max_range_m = 0;
  EXPECT_FALSE(ignored(person(60, 80), rules));
  EXPECT_TRUE(ignored(person(1, 1), rules));
}

TEST(PrCsv, HasTheHeaderAndOneRowPerPoint) {
  PrCurve curve;
  EXPECT_EQ(pr_csv(curve), "recall,precision,threshold\n");
  curve.points = {{0.25, 1.0, 0.9f}, {0.5, 2.0 / 3.0, 0.7f}, {0.75, 0.6, 1.5e-7f}};
  EXPECT_EQ(pr_csv(curve),
            "recall,precision,threshold\n"
            "0.250000,1.000000,0.9\n"
            "0.500000,0.666667,0.7\n"
            "0.750000,0.600000,1.5e-07\n");
}

}  // namespace
}  // namespace pnlidar::eval
