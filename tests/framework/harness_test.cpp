// The one-stage harness: a stage from a YAML snippet, fed and read by port name.

#include "fixtures/fixture_payloads.h"
#include "pnlidar/testing/stage_harness.h"
#include "test_support.h"

namespace pnlidar::test {
namespace {

using pnlidar::testing::StageHarness;

TEST(StageHarness, RunsOneStageOnPushedPayloads) {
  StageHarness h(R"(
type: fixture.scale
params: {factor: 4, mode: add}
)",
                 {fixture("good")});
  h.push("in", std::make_shared<fixture::Number>(1.5));
  ASSERT_TRUE(h.run());
  auto out = h.output<fixture::Number>("out");
  ASSERT_TRUE(out);
  EXPECT_DOUBLE_EQ(out->value, 5.5);
}

TEST(StageHarness, DescribesAnInputAsItsProducerWould) {
  StageHarness h("type: fixture.scale\nparams: {expect_unit: m}",
                 testing::StageHarnessOptions{{fixture("good")}, {}, {{"in", {{"unit", "m"}}}}});
  h.push("in", std::make_shared<fixture::Number>(2.0));
  ASSERT_TRUE(h.run());
  EXPECT_DOUBLE_EQ(h.output<fixture::Number>("out")->value, 4.0);
}

TEST(StageHarness, SkipsTheStageWhenARequiredInputIsMissing) {
  StageHarness h("type: fixture.scale", {fixture("good")});
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.output_packet("out"), nullptr);
}

TEST(StageHarness, CollectsEvaluatorMetrics) {
  StageHarness h("type: fixture.sum", {fixture("good")});
  for (double v : {1.0, 2.0, 4.0}) {
    h.push("in", std::make_shared<fixture::Number>(v));
    h.run();
  }
  auto m = h.metrics();
  EXPECT_EQ(m["stage"]["sum"], 7.0);
  EXPECT_EQ(m["stage"]["frames"], 3);
}

TEST(StageHarness, ReportsSourcesEndOfStream) {
  StageHarness h("{type: fixture.counter, params: {count: 2}}", {fixture("good")});
  EXPECT_TRUE(h.run());
  EXPECT_TRUE(h.run());
  EXPECT_FALSE(h.run());
  h.reset();
  EXPECT_TRUE(h.run());
}

TEST(StageHarness, RunsTheEndOfStreamPassAndReadsWhatItEmitted) {
  StageHarness h("type: fixture.hold", {fixture("good")});
  for (double v : {1.0, 2.0, 4.0}) {
    h.push("in", std::make_shared<fixture::Number>(v));
    ASSERT_TRUE(h.run());
    EXPECT_EQ(h.output_packet("out"), nullptr);  // held back during the frames
  }
  h.push("in", std::make_shared<fixture::Number>(100.0));  // dropped: finish has no inputs
  h.finish();
  auto out = h.output<fixture::Number>("out");
  ASSERT_TRUE(out);
  EXPECT_DOUBLE_EQ(out->value, 7.0);
  EXPECT_THROW(h.run(), RuntimeError);
}

TEST(StageHarness, ValidatesASnippetWithTheSameMessagesAsAPipeline) {
  Diagnostics d = StageHarness::validate("type: fixture.scale\nparams: {factor: 0}\n", {fixture("good")});
  EXPECT_TRUE(mentions(d, "<harness>:2:18: stage 'stage' (fixture.scale): params.factor = 0; must be > 0")) << d.str();
  EXPECT_THROW(StageHarness("type: fixture.scale\nparams: {factor: 0}\n", {fixture("good")}), ConfigError);
}

}  // namespace
}  // namespace pnlidar::test
