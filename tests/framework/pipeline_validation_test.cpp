// The validator: every class of configuration error is caught before any frame runs, all
// of them at once, each at its exact file:line:col with the stage's name and type.

#include "pnlidar/pipeline.h"
#include "pnlidar/testing/scratch_dir.h"
#include "test_support.h"

namespace pnlidar::test {
namespace {

Diagnostics problems(const std::string& yaml, std::vector<std::string> sets = {}) {
  StageRegistry registry;
  LoadOptions options;
  options.default_plugins = false;
  options.plugin_paths = {fixture("good")};
  options.sets = std::move(sets);
  try {
    load_pipeline_text(yaml, "p.yaml", options, registry);
  } catch (const ConfigError& e) {
    return e.diagnostics();
  }
  return {};
}

::testing::AssertionResult has(const Diagnostics& d, const std::string& needle) {
  if (mentions(d, needle)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no diagnostic contains\n  " << needle << "\ngot:\n" << d.str();
}

const char* kHeader = "schema: pnlidar.pipeline/v1\n";

TEST(PipelineValidation, AcceptsAWellFormedPipeline) {
  Diagnostics d = problems(std::string(kHeader) + R"(name: ok
stages:
  - name: src
    type: fixture.counter
    outputs: {out: numbers}
  - name: double
    type: fixture.scale
    inputs: {in: numbers}
    params: {factor: 3}
)");
  EXPECT_TRUE(d.empty()) << d.str();
}

TEST(PipelineValidation, ReportsYamlSyntaxErrorsWithTheirPosition) {
  Diagnostics d = problems(std::string(kHeader) + "stages:\n  - name: [unclosed\n");
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d.items()[0].where.file, "p.yaml");
  EXPECT_GT(d.items()[0].where.line, 1);
  EXPECT_TRUE(has(d, "YAML syntax error"));
}

TEST(PipelineValidation, RequiresTheSchema) {
  EXPECT_TRUE(has(problems("stages: []\n"), "p.yaml:1:1: missing 'schema: pnlidar.pipeline/v1'"));
  EXPECT_TRUE(has(problems("schema: other/v9\nstages: []\n"), "p.yaml:1:9: unsupported schema 'other/v9'"));
}

TEST(PipelineValidation, SuggestsTheNearestKnownKeyForAnUnknownOne) {
  Diagnostics d = problems(std::string(kHeader) + R"(stagse: []
stages:
  - name: src
    type: fixture.counter
    paramz: {count: 1}
)");
  EXPECT_TRUE(has(d, "p.yaml:2:1: unknown key 'stagse' in the pipeline; did you mean 'stages'?"));
  EXPECT_TRUE(has(d, "p.yaml:6:5: stage 'src': unknown key 'paramz' in a stage; did you mean 'params'?"));
}

TEST(PipelineValidation, SuggestsTheNearestStageTypeForAnUnknownOne) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.countr
)");
  EXPECT_TRUE(has(d, "p.yaml:4:11: stage 'src': unknown stage type 'fixture.countr'; did you mean 'fixture.counter'?"));
}

TEST(PipelineValidation, ChecksParameterTypesRangesChoicesAndNames) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
    params: {count: many}
  - name: s1
    type: fixture.scale
    inputs: {in: src.out}
    params:
      factor: -1
      mode: divide
      factr: 2
)");
  EXPECT_TRUE(has(d, "p.yaml:5:21: stage 'src' (fixture.counter): params.count = many; expected an integer (int)"));
  EXPECT_TRUE(has(d, "p.yaml:10:15: stage 's1' (fixture.scale): params.factor = -1; must be > 0"));
  EXPECT_TRUE(has(d, "p.yaml:11:13: stage 's1' (fixture.scale): params.mode = divide; must be one of: multiply, add"));
  EXPECT_TRUE(has(d, "p.yaml:12:7: stage 's1' (fixture.scale): unknown parameter 'factr'; did you mean 'factor'?"));
  EXPECT_EQ(d.size(), 4u) << d.str();
}

TEST(PipelineValidation, ReadsListsOfIntegerListsAndChecksEveryNumber) {
  const std::string stages = std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 0, high: 1, spans: SPANS}
)";
  auto with = [&](const std::string& spans) {
    std::string y = stages;
    y.replace(y.find("SPANS"), 5, spans);
    return problems(y);
  };
  EXPECT_TRUE(with("[[0, 600, 10], [7200, 50, 96]]").empty());
  EXPECT_TRUE(with("[]").empty());
  EXPECT_TRUE(has(with("[[0, 6], [1, -2]]"), "params.spans = [[0, 6], [1, -2]]; element [1, -2] must be >= 0"));
  EXPECT_TRUE(has(with("[0, 6]"), "element 0: expected a list of integers"));
  EXPECT_TRUE(has(with("[[0, x]]"), "element [0, x]: x: expected an integer"));
  EXPECT_TRUE(has(with("7"), "expected a list of lists"));
}

TEST(PipelineValidation, ReportsMissingRequiredParametersAndCrossFieldRules) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 1}
  - name: w2
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 5, high: 2}
)");
  EXPECT_TRUE(has(d, "p.yaml:5:5: stage 'w' (fixture.window): params.high is required (double: upper bound)"));
  EXPECT_TRUE(has(d, "p.yaml:12:28: stage 'w2' (fixture.window): params.high = 2; must be greater than low"));
}

TEST(PipelineValidation, ARefusedParameterIsReportedOnceNotAgainByTheCrossFieldCheck) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: x, high: 2}
)");
  EXPECT_TRUE(has(d, "params.low = x; expected a number (double)")) << d.str();
  // Without the refused value the cross-field rule cannot run, and says nothing.
  EXPECT_EQ(d.size(), 1u) << d.str();
  EXPECT_FALSE(has(d, "parameter check failed")) << d.str();
}

TEST(PipelineValidation, CrossFieldRulesRunBesideARefusedParameterWithItsDefault) {
  // Every mistake in one run: margin is out of its range, and low/high break the stage's own rule.
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 5, high: 2, margin: -1}
)");
  EXPECT_TRUE(has(d, "params.margin = -1; must be >= 0")) << d.str();
  EXPECT_TRUE(has(d, "params.high = 2; must be greater than low (checked with the default of params.margin in "
                     "place of the value refused above)"))
      << d.str();
  EXPECT_EQ(d.size(), 2u) << d.str();
}

TEST(PipelineValidation, ARefusedParameterIsNotReportedAgainByTheCrossFieldRuleOnItsDefault) {
  // The default margin (0) with low = high breaks the margin rule too; only the user's mistakes show.
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: w
    type: fixture.window
    inputs: {in: src.out}
    params: {low: 1, high: 1, margin: -1}
)");
  EXPECT_TRUE(has(d, "params.margin = -1; must be >= 0")) << d.str();
  EXPECT_TRUE(has(d, "params.high = 1; must be greater than low")) << d.str();
  EXPECT_FALSE(has(d, "must be less than half")) << d.str();
  EXPECT_EQ(d.size(), 2u) << d.str();
}

TEST(PipelineValidation, CatchesAStreamNobodyProduces) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
    outputs: {out: numbers}
  - name: s
    type: fixture.scale
    inputs: {in: numbrs}
)");
  EXPECT_TRUE(has(d, "p.yaml:8:18: stage 's' (fixture.scale): input 'in' reads stream 'numbrs', which no stage "
                     "produces; did you mean 'numbers'?"));
}

TEST(PipelineValidation, CatchesAnUnconnectedRequiredInput) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: s
    type: fixture.scale
)");
  EXPECT_TRUE(has(d, "p.yaml:3:5: stage 's' (fixture.scale): input 'in' (fixture.Number) is not connected"));
}

TEST(PipelineValidation, CatchesTwoProducersOfOneStream) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: a
    type: fixture.counter
    outputs: {out: numbers}
  - name: b
    type: fixture.counter
    outputs: {out: numbers}
)");
  EXPECT_TRUE(has(d, "p.yaml:8:20: stage 'b' (fixture.counter): stream 'numbers' has two producers: output 'out' "
                     "here and stage 'a' (output 'out', at p.yaml:5:20)"));
}

TEST(PipelineValidation, CatchesATypeMismatchBetweenPorts) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: words
    type: fixture.text
  - name: s
    type: fixture.scale
    inputs: {in: words.out}
)");
  EXPECT_TRUE(has(d, "p.yaml:7:18: stage 's' (fixture.scale): input 'in' expects fixture.Number but stream "
                     "'words.out' carries fixture.Text (from output 'out' of stage 'words')"));
}

TEST(PipelineValidation, CatchesACycleAndNamesItsStages) {
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: x
    type: fixture.add
    inputs: {a: src.out, b: y.out}
  - name: y
    type: fixture.scale
    inputs: {in: x.out}
)");
  EXPECT_TRUE(has(d, "stage 'x' (fixture.add): the stream graph has a cycle: y -> x -> y"));
}

TEST(PipelineValidation, CollectsEveryErrorBeforeFailing) {
  Diagnostics d = problems(std::string(kHeader) + R"(colour: red
stages:
  - name: a
    type: fixture.nope
  - name: b
    type: fixture.scale
    inputs: {in: missing}
    params: {factor: 0}
)");
  EXPECT_GE(d.size(), 4u) << d.str();
}

TEST(PipelineValidation, SubstitutesEnvironmentVariables) {
  ::setenv("PNLIDAR_TEST_FACTOR", "-4", 1);
  Diagnostics d = problems(std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: s
    type: fixture.scale
    inputs: {in: src.out}
    params: {factor: "${PNLIDAR_TEST_FACTOR}", mode: "${PNLIDAR_TEST_UNSET_MODE:-add}"}
)");
  ::unsetenv("PNLIDAR_TEST_FACTOR");
  // The substituted text is checked like any other value, at the place it came from; a
  // quoted reference alone reads as the number it gives.
  EXPECT_TRUE(has(d, "p.yaml:8:22: stage 's' (fixture.scale): params.factor = -4; must be > 0"));
  Diagnostics unset = problems(std::string(kHeader) + "name: ${PNLIDAR_TEST_NOT_SET}\nstages: []\n");
  EXPECT_TRUE(has(unset, "p.yaml:2:7: environment variable 'PNLIDAR_TEST_NOT_SET' is not set"));
}

// The rule for ${...}: a scalar that is one reference and nothing else takes the type of the
// value it gives, quoted (flow style) or not (block style); text around a reference makes a
// string, as does a quoted scalar with no reference.
TEST(PipelineValidation, AReferenceAloneTakesTheTypeOfItsValueInBothStyles) {
  ::setenv("PNLIDAR_TEST_FACTOR", "1.5", 1);
  const std::string stages = std::string(kHeader) + "stages:\n  - name: src\n    type: fixture.counter\n"
                             "  - name: s\n    type: fixture.scale\n    inputs: {in: src.out}\n";
  EXPECT_TRUE(problems(stages + "    params: {factor: \"${PNLIDAR_TEST_FACTOR}\"}\n").empty());
  EXPECT_TRUE(problems(stages + "    params: {factor: \"${PNLIDAR_TEST_UNSET_FACTOR:-2.5}\"}\n").empty());
  EXPECT_TRUE(problems(stages + "    params:\n      factor: ${PNLIDAR_TEST_FACTOR}\n").empty());
  EXPECT_TRUE(has(problems(stages + "    params: {factor: \"x${PNLIDAR_TEST_FACTOR}\"}\n"),
                  "params.factor = x1.5; expected a number"));
  EXPECT_TRUE(has(problems(stages + "    params: {factor: \"1.5\"}\n"), "params.factor = 1.5; expected a number"));
  // Unquoted in a flow map, YAML itself refuses it: the message says to quote it.
  EXPECT_TRUE(has(problems(stages + "    params: {factor: ${PNLIDAR_TEST_FACTOR}}\n"),
                  "quote a ${...} reference: \"${VAR:-1.5}\""));
  ::unsetenv("PNLIDAR_TEST_FACTOR");
}

TEST(PipelineValidation, OverridesFromTheCommandLineAreCheckedWithTheirOwnLocation) {
  std::string yaml = std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: s
    type: fixture.scale
    inputs: {in: src.out}
)";
  EXPECT_TRUE(problems(yaml, {"s.factor=3", "s.params.mode=add"}).empty());
  Diagnostics d = problems(yaml, {"s.factor=-1", "t.factor=1", "s.fctor=2", "nonsense"});
  EXPECT_TRUE(has(d, "--set[1]:1:10: stage 's' (fixture.scale): params.factor = -1; must be > 0"));
  EXPECT_TRUE(has(d, "--set[2]:1:1: no stage named 't' in p.yaml; did you mean 's'?"));
  EXPECT_TRUE(has(d, "--set[3]:1:3: stage 's' (fixture.scale): unknown parameter 'fctor'; did you mean 'factor'?"));
  EXPECT_TRUE(has(d, "--set[4]:1:1: 'nonsense' is not of the form <stage>.<param>=<value>"));
}

TEST(PipelineValidation, SwappingAStageTypeFromTheCommandLineDropsTheOldTypesParameters) {
  std::string yaml = std::string(kHeader) + R"(stages:
  - name: src
    type: fixture.counter
  - name: s
    type: fixture.scale
    inputs: {in: src.out}
    params: {factor: 3}
  - name: m
    type: fixture.sum
    inputs: {in: s.out}
)";
  // fixture.window has no 'factor' but needs low/high: the swap is an ablation lever.
  EXPECT_TRUE(problems(yaml, {"s.type=fixture.window", "s.low=0", "s.high=10"}).empty());
  Diagnostics d = problems(yaml, {"s.type=fixture.windw"});
  EXPECT_TRUE(has(d, "--set[1]:1:8: stage 's': unknown stage type 'fixture.windw'; did you mean 'fixture.window'?"));
}

TEST(PipelineValidation, SchedulesStagesTopologicallyKeepingFileOrderForTies) {
  StageRegistry registry;
  LoadOptions options;
  options.default_plugins = false;
  options.plugin_paths = {fixture("good")};
  auto vp = load_pipeline_text(std::string(kHeader) + R"(stages:
  - name: sum
    type: fixture.sum
    inputs: {in: b.out}
  - name: b
    type: fixture.scale
    inputs: {in: a.out}
  - name: a
    type: fixture.counter
  - name: other
    type: fixture.counter
)",
                               "p.yaml", options, registry);
  std::vector<std::string> order;
  for (const auto& s : vp.stages) order.push_back(s.config.name);
  EXPECT_EQ(order, (std::vector<std::string>{"a", "b", "sum", "other"}));
}

TEST(PipelineValidation, ReadsPipelineFilesAndNamesAMissingOne) {
  StageRegistry registry;
  LoadOptions options;
  options.default_plugins = false;
  try {
    load_pipeline("/no/such/pipeline.yaml", options, registry);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(has(e.diagnostics(), "/no/such/pipeline.yaml: cannot open pipeline: no such file"));
  }
  try {
    load_pipeline("/", options, registry);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(has(e.diagnostics(), "/: cannot open pipeline: it is a directory")) << e.what();
  }
}


ValidatedPipeline load_file(const std::filesystem::path& file, StageRegistry& registry,
                            std::vector<std::string> sets = {}) {
  LoadOptions options;
  options.default_plugins = false;
  options.plugin_paths = {fixture("good")};
  options.sets = std::move(sets);
  return load_pipeline(file, options, registry);
}

Diagnostics file_problems(const std::filesystem::path& file) {
  StageRegistry registry;
  try {
    load_file(file, registry);
  } catch (const ConfigError& e) {
    return e.diagnostics();
  }
  return {};
}

const char* kBase = R"(schema: pnlidar.pipeline/v1
name: base
seed: 3
stages:
  - name: src
    type: fixture.counter
    params: {count: 4}
  - name: scale
    type: fixture.scale
    inputs: {in: src.out}
  - name: check
    type: fixture.fail
    params: {when: close, file: data/x.txt}
)";

TEST(PipelineExtends, StartsFromTheBaseChangesItWithSetAndAddsStages) {
  testing::ScratchDir dir;
  dir.write("bases/base.yaml", kBase);
  auto child = dir.write("variant.yaml", R"(schema: pnlidar.pipeline/v1
extends: bases/base.yaml
name: variant
set:
  - scale.factor=5
  - src.count=2
stages:
  - name: total
    type: fixture.sum
    inputs: {in: scale.out}
)");
  StageRegistry registry;
  ValidatedPipeline vp = load_file(child, registry, {"scale.mode=add"});
  EXPECT_EQ(vp.spec.name, "variant");
  EXPECT_EQ(vp.spec.seed, 3u);
  std::map<std::string, const ValidatedStage*> by_name;
  for (const auto& s : vp.stages) by_name[s.config.name] = &s;
  ASSERT_EQ(by_name.size(), 4u);
  EXPECT_DOUBLE_EQ(by_name["scale"]->params.get<double>("factor"), 5.0);
  EXPECT_EQ(by_name["scale"]->params.get<std::string>("mode"), "add");  // the command line still applies
  EXPECT_EQ(by_name["src"]->params.get<std::int64_t>("count"), 2);
  // A path written in the base resolves against the base's folder, not the variant's.
  EXPECT_EQ(std::filesystem::path(by_name["check"]->params.get<std::string>("file")),
            (dir.path() / "bases/data/x.txt").lexically_normal());
}

TEST(PipelineExtends, PutsAStageInFrontOfAnotherBySettingItsInput) {
  testing::ScratchDir dir;
  dir.write("base.yaml", kBase);
  auto child = dir.write("variant.yaml", R"(schema: pnlidar.pipeline/v1
extends: base.yaml
set:
  - scale.inputs.in=pre.out
stages:
  - name: pre
    type: fixture.scale
    inputs: {in: src.out}
    params: {factor: 3}
)");
  StageRegistry registry;
  ValidatedPipeline vp = load_file(child, registry);
  const ValidatedStage* scale = nullptr;
  for (const auto& s : vp.stages)
    if (s.config.name == "scale") scale = &s;
  ASSERT_TRUE(scale);
  ASSERT_EQ(scale->config.inputs.size(), 1u);
  EXPECT_EQ(scale->config.inputs[0].port, "in");
  EXPECT_EQ(scale->config.inputs[0].stream, "pre.out");
  EXPECT_EQ(scale->config.inputs[0].where.str(), child.string() + ":4:21");
}

TEST(PipelineExtends, ABadInputSetIsReportedWhereItIsWritten) {
  testing::ScratchDir dir;
  dir.write("base.yaml", kBase);
  auto child = dir.write("variant.yaml", "schema: pnlidar.pipeline/v1\nextends: base.yaml\nset:\n"
                                         "  - scale.inputs.in=nosuch.out\n  - scale.inputs.=src.out\n"
                                         "  - scale.inputs.in=\n");
  Diagnostics d = file_problems(child);
  const std::string f = child.string();
  EXPECT_TRUE(has(d, f + ":4:21:")) << d.str();
  EXPECT_TRUE(has(d, "nosuch")) << d.str();
  EXPECT_TRUE(has(d, f + ":5:11: stage 'scale' (fixture.scale): inputs.<port> names one input port")) << d.str();
  EXPECT_TRUE(has(d, f + ":6:21: stage 'scale' (fixture.scale): inputs.in must name a stream")) << d.str();
}

TEST(PipelineExtends, ABadSetEntryIsReportedWhereItIsWritten) {
  testing::ScratchDir dir;
  dir.write("base.yaml", kBase);
  auto child = dir.write("variant.yaml", "schema: pnlidar.pipeline/v1\nextends: base.yaml\nset:\n  - scale.factor=-1\n  - scael.factor=2\n");
  Diagnostics d = file_problems(child);
  const std::string f = child.string();
  EXPECT_TRUE(has(d, f + ":4:18: stage 'scale' (fixture.scale): params.factor = -1; must be > 0")) << d.str();
  EXPECT_TRUE(has(d, f + ":5:5: no stage named 'scael'")) << d.str();
  EXPECT_TRUE(has(d, "did you mean 'scale'?")) << d.str();
}

TEST(PipelineExtends, RefusesACycleADuplicateStageAMissingBaseAndSetWithoutBase) {
  testing::ScratchDir dir;
  auto a = dir.write("a.yaml", "schema: pnlidar.pipeline/v1\nextends: b.yaml\n");
  dir.write("b.yaml", "schema: pnlidar.pipeline/v1\nextends: a.yaml\n");
  EXPECT_TRUE(has(file_problems(a), "is there a cycle?"));

  dir.write("base.yaml", kBase);
  auto dup = dir.write("dup.yaml", "schema: pnlidar.pipeline/v1\nextends: base.yaml\nstages:\n  - name: src\n    type: fixture.counter\n");
  EXPECT_TRUE(has(file_problems(dup), "stage 'src' is already in the pipeline this one extends"));

  auto missing = dir.write("missing.yaml", "schema: pnlidar.pipeline/v1\nextends: nowhere.yaml\n");
  EXPECT_TRUE(has(file_problems(missing), missing.string() + ":2:10: cannot open the pipeline it extends"));

  // A directory opens as an empty stream; it must not read as an empty pipeline named "/".
  auto folder = dir.write("folder.yaml", "schema: pnlidar.pipeline/v1\nextends: /\n");
  EXPECT_TRUE(has(file_problems(folder), folder.string() + ":2:10: cannot open the pipeline it extends, /: it is a directory"))
      << file_problems(folder).str();

  auto lonely = dir.write("lonely.yaml", "schema: pnlidar.pipeline/v1\nset: [x.y=1]\nstages: []\n");
  EXPECT_TRUE(has(file_problems(lonely), "'set' changes the pipeline named by 'extends', and there is none"));
}

}  // namespace
}  // namespace pnlidar::test
