// The [first, last] frame ranges stages take (pnlidar/sequence_range.h).

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pnlidar/contract.h"
#include "pnlidar/params.h"
#include "pnlidar/sequence_range.h"
#include "pnlidar/stage.h"

namespace pnlidar {
namespace {

Params with_range(std::vector<std::int64_t> v) {
  Params p;
  p.set("frames", {ParamValue(std::move(v)), {}, false});
  return p;
}

std::vector<std::string> issues_of(std::vector<std::int64_t> v) {
  std::vector<ParamIssue> issues;
  check_sequence_range(with_range(std::move(v)), "frames", issues);
  std::vector<std::string> out;
  for (const ParamIssue& i : issues) {
    EXPECT_EQ(i.param, "frames");
    out.push_back(i.message);
  }
  return out;
}

TEST(SequenceRange, ContainsBothEndsAndNoEndWithoutALast) {
  const SequenceRange r = *sequence_range_of(with_range({5, 9}), "frames");
  EXPECT_FALSE(r.contains(4));
  EXPECT_TRUE(r.contains(5));
  EXPECT_TRUE(r.contains(9));
  EXPECT_FALSE(r.contains(10));
  const SequenceRange open = *sequence_range_of(with_range({5, -1}), "frames");
  EXPECT_FALSE(open.last);
  EXPECT_TRUE(open.contains(1'000'000'000));
  EXPECT_FALSE(sequence_range_of(with_range({}), "frames")) << "[]: no range";
}

TEST(SequenceRange, DeclaresEveryFrameOrNoneByDefault) {
  Contract c;
  declare_sequence_range(c, "sequence_range").doc("scored frames");
  declare_sequence_range(c, "test_sequence_range", /*may_be_empty=*/true);
  ASSERT_EQ(c.params().size(), 2u);
  EXPECT_EQ(to_string(*c.params()[0].default_val()), "[0, -1]");
  EXPECT_EQ(c.params()[0].doc_text(), "scored frames");
  EXPECT_NE(c.params()[0].check(std::vector<std::int64_t>{}), "") << "[] only where declared so";
  EXPECT_NE(c.params()[0].check(std::vector<std::int64_t>{0, -2}), "");
  EXPECT_EQ(to_string(*c.params()[1].default_val()), "[]");
  EXPECT_EQ(c.params()[1].check(std::vector<std::int64_t>{}), "");
  EXPECT_EQ(c.params()[1].check(std::vector<std::int64_t>{7}), "") << "left to check_sequence_range, which names it";
}

TEST(SequenceRange, RefusesARangeThatBeginsBelowZeroOrEndsBeforeItBegins) {
  EXPECT_TRUE(issues_of({0, -1}).empty());
  EXPECT_TRUE(issues_of({3, 3}).empty());
  EXPECT_TRUE(issues_of({}).empty());
  EXPECT_EQ(issues_of({-1, 3}), std::vector<std::string>{"the first sequence is -1; it must be >= 0"});
  EXPECT_EQ(issues_of({9, 3}),
            std::vector<std::string>{"the last sequence, 3, is before the first, 9 (use -1 for no end)"});
  EXPECT_EQ(issues_of({7}), std::vector<std::string>{"give [first, last] (last -1: no end), or [] for none"});
}

TEST(FramePlan, CountsAndFindsTheLastAnnouncedFrameInARange) {
  const auto plan = FramePlan::announced_in({{"segments", {{0, 600, 10}, {7200, 50, 96}}}});
  ASSERT_TRUE(plan);
  auto in = [&](std::uint64_t first, std::optional<std::uint64_t> last) { return plan->frames_in({first, last}); };
  EXPECT_EQ(in(7200, std::nullopt), 50u);
  EXPECT_EQ(in(0, 5990), 600u);
  EXPECT_EQ(in(5, 25), 2u);       // 10 and 20
  EXPECT_EQ(in(7200, 7296), 2u);  // 7200 and 7296
  EXPECT_EQ(in(7201, 7295), 0u);
  EXPECT_EQ(in(6000, 7000), 0u);
  EXPECT_EQ(in(0, std::nullopt), 650u);
  EXPECT_EQ(plan->last_in({0, 50}), 50u);
  EXPECT_EQ(plan->last_in({0, 55}), 50u) << "55 is not planned";
  EXPECT_EQ(plan->last_in({0, std::nullopt}), 7200u + 49 * 96);
  EXPECT_EQ(plan->last_in({5991, 7000}), std::nullopt);
}

TEST(FramePlan, NoneWithoutAnAnnouncementAndAnErrorNamingABadSegment) {
  EXPECT_FALSE(FramePlan::announced_in(nlohmann::json::object()));
  EXPECT_FALSE(FramePlan::announced_in(nullptr));
  for (const nlohmann::json& bad : {nlohmann::json{{0, 5, 0}}, nlohmann::json{{0, 0, 1}}, nlohmann::json{{-1, 5, 1}},
                                    nlohmann::json{{0, 5}}, nlohmann::json{{"a", 5, 1}}}) {
    try {
      FramePlan::announced_in({{"segments", bad}});
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad[0].dump()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(FramePlan::announced_in({{"segments", 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace pnlidar
