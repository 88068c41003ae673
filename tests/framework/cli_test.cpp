// The pnlidar command line, run as a user would: output, files written, exit codes.

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace pnlidar::test {
namespace {

using Result = CommandResult;

Result cli(const std::string& args) { return run_command(std::string(PNLIDAR_CLI) + " --plugin-path " + fixture("good").string() + " " + args); }

std::string pipeline(const std::string& name) {
  return (std::filesystem::path(PNLIDAR_SOURCE_DIR) / "tests/fixtures/pipelines" / name).string();
}

TEST(Cli, ListsStageTypesAsTextAndJson) {
  Result text = cli("plugins");
  EXPECT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("fixture.counter"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("pnlidar_fixture_good.so"), std::string::npos) << text.out;
  Result json = cli("plugins --json");
  ASSERT_EQ(json.code, 0) << json.out;
  auto j = nlohmann::json::parse(json.out);
  bool found = false;
  for (const auto& s : j["stages"])
    if (s["type"] == "fixture.scale") {
      found = true;
      EXPECT_EQ(s["category"], "filter");
      EXPECT_EQ(s["doc"], "Scales or offsets a number");
    }
  EXPECT_TRUE(found);
}

TEST(Cli, DescribesPortsAndParameters) {
  Result r = cli("describe fixture.scale");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("factor"), std::string::npos);
  EXPECT_NE(r.out.find("> 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("one of: multiply, add"), std::string::npos) << r.out;
  auto j = nlohmann::json::parse(cli("describe fixture.scale --json").out);
  EXPECT_EQ(j["params"][0]["name"], "factor");
  EXPECT_EQ(j["params"][0]["exclusive_minimum"], 0.0);
  EXPECT_EQ(j["inputs"][0]["type"], "fixture.Number");
  Result unknown = cli("describe fixture.scael");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("did you mean 'fixture.scale'?"), std::string::npos) << unknown.out;
}

TEST(Cli, ValidateReportsEveryErrorWithItsLocationAndExitsWithTwo) {
  Result ok = cli("validate " + pipeline("sum.yaml"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  Result bad = cli("validate " + pipeline("broken.yaml"));
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("broken.yaml:6:21: stage 'src' (fixture.counter): params.count = -3; must be >= 0"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("broken.yaml:8:11: stage 'double': unknown stage type 'fixture.scael'; did you mean "
                         "'fixture.scale'?"),
            std::string::npos)
      << bad.out;
}

TEST(Cli, RunWritesMetricsAndTimings) {
  TempDir tmp;
  Result r = cli("run " + pipeline("sum.yaml") + " --output " + tmp.path().string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream m(tmp / "metrics.json"), t(tmp / "timings.json");
  auto metrics = nlohmann::json::parse(m);
  auto timings = nlohmann::json::parse(t);
  EXPECT_EQ(metrics["total"]["kind"], "sum");
  EXPECT_EQ(metrics["total"]["sum"], 110.0);  // 2 * (1 + ... + 10)
  EXPECT_EQ(timings["frames"], 10);
  EXPECT_EQ(timings["stages"]["double"]["calls"], 10);
}

TEST(Cli, RunAppliesOverridesAndFrameLimits) {
  TempDir tmp;
  Result r = cli("run " + pipeline("sum.yaml") + " --set double.factor=3 --frames 4 -o " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream m(tmp / "metrics.json");
  EXPECT_EQ(nlohmann::json::parse(m)["total"]["sum"], 30.0);  // 3 * (1 + 2 + 3 + 4)
  // run.json records what ran: the override and every resolved parameter, defaults too.
  std::ifstream runfile(tmp / "run.json");
  auto run = nlohmann::json::parse(runfile);
  EXPECT_EQ(run["overrides"][0], "double.factor=3");
  EXPECT_EQ(run["stages"][1]["params"]["factor"], 3.0);
  EXPECT_EQ(run["stages"][1]["params"]["mode"], "multiply");
  EXPECT_EQ(run["stages"][1]["inputs"]["in"], "src.out");
  EXPECT_EQ(run["outcome"], "completed");
  EXPECT_EQ(run["frames"], 4);
  EXPECT_NE(r.out.find("completed after 4 frames"), std::string::npos) << r.out;
}

TEST(Cli, RunSwapsAStageTypeFromTheCommandLine) {
  TempDir tmp;
  Result r = cli("run " + pipeline("sum.yaml") + " --set double.type=fixture.window --set double.low=3 --set "
                 "double.high=5 -q -o " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream m(tmp / "metrics.json");
  EXPECT_EQ(nlohmann::json::parse(m)["total"]["sum"], 12.0);  // 3 + 4 + 5
}

TEST(Cli, RunExitsWithOneOnARuntimeErrorAndKeepsTheMetricsSoFar) {
  TempDir tmp;
  Result r = cli("run " + pipeline("fails.yaml") + " -q -o " + tmp.path().string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("stage 'boom' (fixture.fail): frame 4: deliberate failure in process"), std::string::npos)
      << r.out;
  std::ifstream m(tmp / "metrics.json");
  EXPECT_EQ(nlohmann::json::parse(m)["total"]["frames"], 4);
}

TEST(Cli, ConfigurationErrorsExitWithTwoAndRunNothing) {
  TempDir tmp;
  Result r = cli("run " + pipeline("broken.yaml") + " -o " + tmp.path().string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("nothing ran"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(tmp / "metrics.json"));
  EXPECT_EQ(cli("run /no/such.yaml").code, 2);
  EXPECT_EQ(cli("frobnicate").code, 2);
}

TEST(Cli, ResumeNeedsTheOutputFolderOfAnEarlierRun) {
  Result none = cli("run " + pipeline("sum.yaml") + " --resume");
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_NE(none.out.find("--resume continues the run in an --output folder"), std::string::npos) << none.out;
  Result missing = cli("run " + pipeline("sum.yaml") + " --resume -o /no/such/run");
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find("/no/such/run: nothing to resume"), std::string::npos) << missing.out;
  TempDir tmp;
  EXPECT_EQ(cli("run " + pipeline("sum.yaml") + " -q -o " + tmp.path().string()).code, 0);
  EXPECT_EQ(cli("run " + pipeline("sum.yaml") + " -q --resume -o " + tmp.path().string()).code, 0);
}

TEST(Cli, AcceptsGlobalOptionsAfterTheCommand) {
  std::string cmd = std::string(PNLIDAR_CLI) + " describe fixture.add --plugin-path " + fixture("good").string() +
                    " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(Cli, RefusesABrokenPluginWithAClearMessage) {
  Result r = cli("--plugin-path " + fixture("abi_mismatch").string() + " validate " + pipeline("sum.yaml"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("pnlidar_fixture_abi_mismatch.so"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plugin ABI version 999"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pnlidar::test
