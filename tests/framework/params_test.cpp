// Parameter declarations: constraints, their wording, and typed access.

#include <cmath>

#include "pnlidar/contract.h"
#include "pnlidar/stage.h"
#include "test_support.h"

namespace fixture_placeholder {
struct Dummy : pnlidar::Payload {
  PNLIDAR_PAYLOAD("test.Dummy");
};
}  // namespace fixture_placeholder

namespace pnlidar::test {
namespace {

TEST(ParamSpec, ChecksInclusiveAndExclusiveBounds) {
  ParamSpec p("tolerance", ParamType::Double);
  p.above(0).at_most(2);
  EXPECT_EQ(p.check(0.5), "");
  EXPECT_EQ(p.check(2.0), "");
  EXPECT_EQ(p.check(0.0), "must be in (0, 2]");
  EXPECT_EQ(p.check(std::nan("")), "must be a finite number");
}

TEST(ParamSpec, ChecksChoicesAndListElements) {
  ParamSpec p("features", ParamType::StringList);
  p.choices({"f1", "f2", "f3"}).length(1, 3);
  EXPECT_EQ(p.check(std::vector<std::string>{"f1", "f3"}), "");
  EXPECT_EQ(p.check(std::vector<std::string>{"f1", "f9"}), "element f9 must be one of: f1, f2, f3");
  EXPECT_EQ(p.check(std::vector<std::string>{}), "has 0 elements; must have one of: f1, f2, f3; 1 to 3 elements");
}

TEST(Contract, DeclaresTypedParametersWithDefaults) {
  Contract c;
  c.param<int>("min_points", 5).at_least(1).unit("points").doc("smallest cluster kept");
  c.param("implementation", "fast").choices({"fast", "pcl"});
  c.required<double>("tolerance");
  ASSERT_EQ(c.params().size(), 3u);
  EXPECT_EQ(c.params()[0].type(), ParamType::Int);
  EXPECT_EQ(to_string(*c.params()[0].default_val()), "5");
  EXPECT_EQ(c.params()[1].type(), ParamType::String);
  EXPECT_TRUE(c.params()[2].is_required());
  EXPECT_NE(c.find_param("tolerance"), nullptr);
  EXPECT_TRUE(c.declaration_errors().empty());
}

TEST(Contract, ReportsDuplicateDeclarations) {
  Contract c;
  c.param<double>("x", 1.0);
  c.param<double>("x", 2.0);
  c.output<fixture_placeholder::Dummy>("out");
  c.output<fixture_placeholder::Dummy>("out");
  EXPECT_EQ(c.declaration_errors().size(), 2u);
}

TEST(DidYouMean, SuggestsCloseWordsOnly) {
  EXPECT_EQ(did_you_mean("tolerence", {"tolerance", "min_points"}), "tolerance");
  EXPECT_EQ(did_you_mean("zzz", {"tolerance", "min_points"}), "");
  EXPECT_EQ(did_you_mean("cluster.adaptive", {"clustering.adaptive", "sources.pcd"}), "clustering.adaptive");
}


TEST(ParamIssue, TakesTheParameterNameFromTheStartOfACoresProblem) {
  const ParamIssue spaced = ParamIssue::from_named_problem("cell must be > 0");
  EXPECT_EQ(spaced.param, "cell");
  EXPECT_EQ(spaced.message, "must be > 0");
  const ParamIssue colon = ParamIssue::from_named_problem("head_max_height: must be above head_min_height");
  EXPECT_EQ(colon.param, "head_max_height");
  EXPECT_EQ(colon.message, "must be above head_min_height");
}

TEST(ParamIssue, KeepsAProblemWithoutANameWhole) {
  for (const char* text : {"", "cell", "  must be set", "(x) is wrong", "cell:"}) {
    const ParamIssue issue = ParamIssue::from_named_problem(text);
    EXPECT_EQ(issue.param, "") << text;
    EXPECT_EQ(issue.message, text);
  }
}

}  // namespace
}  // namespace pnlidar::test
