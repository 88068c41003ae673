// Sweep files: what is read, how the cells are made, and what is refused, with where.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sweep/cell_record.h"
#include "sweep/metric_path.h"
#include "sweep/sweep_spec.h"

namespace pnlidar::sweep {
namespace {

namespace fs = std::filesystem;

// A folder with two empty pipeline files, so that the paths exist.
fs::path pipelines_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / "pnlidar_sweep_file_test";
    fs::create_directories(d);
    std::ofstream(d / "a.yaml") << "schema: pnlidar.pipeline/v1\n";
    std::ofstream(d / "b.yaml") << "schema: pnlidar.pipeline/v1\n";
    return d;
  }();
  return dir;
}

SweepSpec parse(const std::string& text, Diagnostics& d) {
  return parse_sweep_text(text, "s.yaml", pipelines_dir(), d);
}

std::vector<std::string> names(const std::vector<Cell>& cells) {
  std::vector<std::string> out;
  for (const auto& c : cells) out.push_back(c.name);
  return out;
}

TEST(SweepFile, ExpandsTheProductOfTheAxesInFileOrder) {
  Diagnostics d;
  const SweepSpec s = parse(R"(schema: pnlidar.sweep/v1
name: t
pipelines: [a.yaml]
axes:
  clusterer:
    adaptive: [cluster.type=clustering.adaptive]
    run: {set: [cluster.type=clustering.run, "ground.z_min=-0.7"], env: {DATA: /d}}
  seed: [1, 2, 3]
metrics: [seg.precision]
)",
                            d);
  ASSERT_TRUE(d.empty()) << d.str();
  const auto cells = expand_cells(s, d);
  ASSERT_TRUE(d.empty()) << d.str();
  EXPECT_EQ(names(cells), (std::vector<std::string>{"adaptive__1", "adaptive__2", "adaptive__3", "run__1", "run__2",
                                                    "run__3"}));
  const Cell& c = cells[4];
  ASSERT_EQ(c.sets.size(), 2u);
  EXPECT_EQ(c.sets[1].text, "ground.z_min=-0.7");
  // Quoted: the location is the first character inside the quotes.
  EXPECT_EQ(c.sets[1].where.str(), "s.yaml:7:47");
  EXPECT_EQ(c.env.at("DATA"), "/d");
  EXPECT_EQ(c.seed, 2u);
  EXPECT_TRUE(s.axes[1].seeds);
  EXPECT_EQ(value_name(s, c, "clusterer"), "run");
  EXPECT_EQ(s.pipelines[0].path, (pipelines_dir() / "a.yaml").lexically_normal());
}

TEST(SweepFile, ExcludeRemovesAndIncludeAddsBack) {
  Diagnostics d;
  const SweepSpec s = parse(R"(schema: pnlidar.sweep/v1
pipelines: [a.yaml, {name: other, path: b.yaml}]
axes:
  x: {p: [], q: []}
  seed: [1, 2]
exclude:
  - {x: q}
  - {pipeline: other, seed: 2}
include:
  - {pipeline: a, x: q, seed: 2}
)",
                            d);
  ASSERT_TRUE(d.empty()) << d.str();
  const auto cells = expand_cells(s, d);
  ASSERT_TRUE(d.empty()) << d.str();
  EXPECT_EQ(names(cells), (std::vector<std::string>{"a__p__1", "a__p__2", "other__p__1", "a__q__2"}));
}

TEST(SweepFile, CollectsEveryProblemWithItsPlace) {
  Diagnostics d;
  const SweepSpec s = parse(R"(schema: pnlidar.sweep/v1
pipelines: [a.yaml, missing.yaml]
axes:
  x:
    p: {set: [a.b=1], colour: red}
    "bad name": []
  seed: [1, one]
metrics: [ok.path, "bad..path"]
workers: 0
extra: 1
)",
                            d);
  const std::string all = d.str();
  EXPECT_NE(all.find("s.yaml:2:21: pipeline"), std::string::npos) << all;
  EXPECT_NE(all.find("no such file"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:5:23: unknown key 'colour' in an axis value"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:6:5: value name 'bad name'"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:7:13: axis 'seed': a list axis holds seeds"), std::string::npos) << all;
  EXPECT_NE(all.find("metric 'bad..path'"), std::string::npos) << all;
  EXPECT_NE(all.find("workers must be an integer"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:10:1: unknown key 'extra'"), std::string::npos) << all;
  EXPECT_EQ(d.size(), 7u) << all;
}

TEST(SweepFile, SelectorsNameKnownAxesAndValues) {
  Diagnostics d;
  const SweepSpec s = parse(R"(schema: pnlidar.sweep/v1
pipelines: a.yaml
axes:
  x: {p: [], q: []}
exclude:
  - {y: p}
  - {x: r}
include:
  - {x: p}
  - {}
)",
                            d);
  ASSERT_EQ(d.size(), 1u) << d.str();  // the empty include entry
  expand_cells(s, d);
  const std::string all = d.str();
  EXPECT_NE(all.find("s.yaml:6:6: no axis named 'y' (axes: x)"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:7:6: axis 'x' has no value 'r' (values: p, q)"), std::string::npos) << all;
}

TEST(SweepFile, RefusesAnotherSchemaAndASweepWithoutPipelines) {
  Diagnostics d;
  parse("schema: pnlidar.pipeline/v1\naxes: {}\n", d);
  const std::string all = d.str();
  EXPECT_NE(all.find("s.yaml:1:9: schema 'pnlidar.pipeline/v1' is not pnlidar.sweep/v1"), std::string::npos) << all;
  EXPECT_NE(all.find("missing 'pipelines'"), std::string::npos) << all;
  Diagnostics syntax;
  parse("schema: [unclosed\n", syntax);
  EXPECT_FALSE(syntax.empty());
}

TEST(SweepFile, AnExcludeThatRemovesEverythingIsAnError) {
  Diagnostics d;
  const SweepSpec s = parse("schema: pnlidar.sweep/v1\npipelines: a.yaml\naxes: {x: {p: []}}\nexclude: [{x: p}]\n", d);
  ASSERT_TRUE(d.empty()) << d.str();
  EXPECT_TRUE(expand_cells(s, d).empty());
  EXPECT_NE(d.str().find("no cells"), std::string::npos);
}

TEST(MetricPath, FindsMetricsThenTimingsAndSaysWhatExistsWhenNot) {
  const nlohmann::json metrics = {{"seg", {{"precision", 0.75}, {"bands", {{{"ap", 0.5}}, {{"ap", 0.25}}}}}},
                                  {"flag", true}};
  const nlohmann::json timings = {{"stages", {{"cluster", {{"median_ms", 1.5}}}}}};
  EXPECT_EQ(lookup_metric(metrics, timings, "seg.precision").value, 0.75);
  EXPECT_EQ(lookup_metric(metrics, timings, "seg.bands.1.ap").value, 0.25);
  EXPECT_EQ(lookup_metric(metrics, timings, "stages.cluster.median_ms").value, 1.5);
  EXPECT_EQ(lookup_metric(metrics, timings, "flag").value, 1.0);
  const auto under = lookup_metric(metrics, timings, "seg.recall");
  EXPECT_FALSE(under.found);
  EXPECT_EQ(under.problem, "metrics.json has 'seg' but no 'recall' under it; there: bands, precision");
  const auto top = lookup_metric(metrics, timings, "nothing.here");
  EXPECT_NE(top.problem.find("metrics.json has: flag, seg; timings.json has: stages"), std::string::npos) << top.problem;
  const auto timing = lookup_metric(metrics, timings, "stages.track.median_ms");
  EXPECT_EQ(timing.problem, "timings.json has 'stages' but no 'track' under it; there: cluster");
}

TEST(CellRecord, RoundTripsAndQuotesCommandsForTheShell) {
  const fs::path dir = pipelines_dir() / "cell";
  fs::create_directories(dir);
  CellRecord r;
  r.name = "a__1";
  r.status = CellStatus::Failed;
  r.exit_code = 2;
  r.log_tail = {"x: bad"};
  r.axes = {{"seed", "1"}};
  write_record(dir, r);
  const auto back = read_record(dir);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->status, CellStatus::Failed);
  EXPECT_EQ(back->exit_code, 2);
  EXPECT_EQ(back->log_tail, r.log_tail);
  EXPECT_EQ(back->axes, r.axes);
  EXPECT_EQ(shell_command({"pnlidar", "run", "--set", "s.list=[1, 2]", "it's"}),
            "pnlidar run --set 's.list=[1, 2]' 'it'\\''s'");
  std::ofstream(dir / "cell.json") << "{\"name\": \"a__1\", \"sta";  // cut short by a crash
  EXPECT_FALSE(read_record(dir));
  std::ofstream(dir / "log.txt") << "one\ntwo\r50%\rdone\nthree\n";
  EXPECT_EQ(log_tail(dir / "log.txt", 2), (std::vector<std::string>{"done", "three"}));
}

}  // namespace
}  // namespace pnlidar::sweep
