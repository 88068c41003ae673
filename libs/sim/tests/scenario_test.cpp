#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

std::vector<std::string> problems_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "pipelines/scenarios/x.yaml");
  } catch (const ScenarioError& error) {
    return error.problems();
  }
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ScenarioErrors, AreAllCollectedWithFileLineColumnAndKey) {
  const std::string yaml =
      "frames: 10\n"
      "sensor:\n"
      "  model: vlp61\n"
      "people:\n"
      "  - kind: walker\n"
      "    speed: -1\n"
      "    path: [[0, 0], [1, 0]]\n"
      "  - kind: standing\n"
      "    at: [1, 2]\n"
      "    heigth: 1.7\n";
  const std::vector<std::string> problems = problems_of(yaml);
  ASSERT_EQ(problems.size(), 3u) << ::testing::PrintToString(problems);
  EXPECT_TRUE(contains(problems[0], "pipelines/scenarios/x.yaml:3:10: sensor.model = vlp61; unknown sensor"))
      << problems[0];
  EXPECT_TRUE(contains(problems[0], "did you mean 'vlp16'?")) << problems[0];
  EXPECT_EQ(problems[1], "pipelines/scenarios/x.yaml:6:12: people[0].speed = -1; must be in [0.3, 2.5]");
  EXPECT_EQ(problems[2],
            "pipelines/scenarios/x.yaml:10:5: people[1]: unknown key 'heigth' for kind 'standing' "
            "(did you mean 'height'?)");
}

TEST(ScenarioErrors, TheExceptionMessageListsEveryProblem) {
  try {
    parse_scenario("frames: 0\nlayout_seed: x\npeopel: []\n", "y.yaml");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(contains(message, "y.yaml:1:9: frames = 0; must be in [1, 1e+08]")) << message;
    EXPECT_TRUE(contains(message, "y.yaml:2:14: layout_seed: expected a number, got 'x'")) << message;
    EXPECT_TRUE(contains(message, "y.yaml:3:1: unknown key 'peopel' (did you mean 'people'?)")) << message;
    EXPECT_EQ(error.problems().size(), 3u);
  }
}

TEST(ScenarioErrors, NameMissingKeysUnknownChoicesAndMaterials) {
  const std::vector<std::string> problems = problems_of(
      "frames: 5\n"
      "objects:\n"
      "  - {type: pilar, at: [1, 1]}\n"
      "  - {type: box, at: [1, 1], size: [1, 1], material: glas}\n"
      "people:\n"
      "  - {kind: walker, speed: 1.0, repeat: forever}\n");
  ASSERT_EQ(problems.size(), 5u) << ::testing::PrintToString(problems);
  EXPECT_TRUE(contains(problems[0], "x.yaml:3:12: objects[0].type = pilar; must be one of box,"));
  EXPECT_TRUE(contains(problems[0], "(did you mean 'pillar'?)"));
  EXPECT_TRUE(contains(problems[1], "x.yaml:4:53: objects[1].material = glas; unknown material (did you mean 'glass'?)"))
      << problems[1];
  EXPECT_TRUE(contains(problems[2], "x.yaml:4:5: objects[1]: missing required key 'height'")) << problems[2];
  EXPECT_TRUE(contains(problems[3], "x.yaml:6:5: people[0]: missing required key 'path'")) << problems[3];
  EXPECT_TRUE(contains(problems[4], "people[0].repeat = forever; must be one of none, loop, pingpong, restart"))
      << problems[4];
}

TEST(ScenarioErrors, SyntaxErrorsAndMissingFilesAreReportedToo) {
  const std::vector<std::string> syntax = problems_of("frames: 5\npeople: [\n");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_TRUE(contains(syntax[0], "pipelines/scenarios/x.yaml:")) << syntax[0];
  EXPECT_TRUE(contains(syntax[0], "YAML syntax error")) << syntax[0];
  try {
    load_scenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_TRUE(contains(error.what(), "/nonexistent/scenario.yaml: cannot open scenario file"));
  }
  // A directory opens as an empty stream: it is refused where it is named, never read as an
  // empty scenario (found by the scenario_yaml fuzz target: "extends: /").
  try {
    load_scenario("/");
    FAIL();
  } catch (const ScenarioError& error) {
    EXPECT_TRUE(contains(error.what(), "/: cannot open scenario file: it is a directory")) << error.what();
  }
  const std::vector<std::string> folder = problems_of("extends: /\nframes: 1\n");
  ASSERT_EQ(folder.size(), 1u);
  EXPECT_TRUE(contains(folder[0], "pipelines/scenarios/x.yaml:1:10: extends = /; cannot open '/': it is a directory"))
      << folder[0];
  const std::vector<std::string> no_length = problems_of("name: empty\n");
  ASSERT_EQ(no_length.size(), 1u);
  EXPECT_TRUE(contains(no_length[0], "missing required key 'frames'"));
}

TEST(Scenario, ReadsUnitsInDegreesAndExpandsGroups) {
  const Scenario scenario = testing::inline_scenario(
      "people:\n"
      "  - {kind: standing, at: [2, 3], heading: 90}\n"
      "  - {kind: group, heights: [1.8, 1.7, 1.2], spacing: 0.5, path: [[0, 0], [5, 0]]}\n");
  ASSERT_EQ(scenario.people.size(), 4u);
  EXPECT_NEAR(scenario.people[0].heading, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(scenario.people[1].group, 1);
  EXPECT_DOUBLE_EQ(scenario.people[1].lateral_offset, 0.5);
  EXPECT_DOUBLE_EQ(scenario.people[2].lateral_offset, 0.0);
  EXPECT_DOUBLE_EQ(scenario.people[3].lateral_offset, -0.5);
  EXPECT_EQ(scenario.people[3].kind, PersonKind::child);
  EXPECT_DOUBLE_EQ(scenario.people[3].path.speed, 1.1);
}

TEST(Scenario, DurationIsConvertedToFramesAtTheSensorRate) {
  const Scenario scenario =
      parse_scenario("duration: 3\nsensor: {model: os1-64, rate_hz: 20}\n", "d.yaml");
  EXPECT_EQ(scenario.frames, 60u);
  EXPECT_EQ(scenario.sensor.name, "os1-64");
  EXPECT_EQ(scenario.name, "d");
}

TEST(Scenario, ExtendsReplacesOnlyTheSectionsItGives) {
  const Scenario base = testing::load_named("atrium_stationary.yaml");
  const Scenario moving = testing::load_named("atrium_moving.yaml");
  EXPECT_EQ(moving.name, "atrium_moving");
  EXPECT_EQ(moving.frames, 7200u);
  EXPECT_EQ(base.robot.path.waypoints.size(), 0u);
  EXPECT_GE(moving.robot.path.waypoints.size(), 2u);
  EXPECT_EQ(moving.objects.size(), base.objects.size());
  EXPECT_EQ(moving.people.size(), base.people.size());
  EXPECT_EQ(moving.layout_seed, base.layout_seed);
}

}  // namespace
}  // namespace pnlidar::sim
