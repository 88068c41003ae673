// Idle people: the default sway keeps them on their spot; fidgeting moves, turns and shapes
// them as people waiting do, deterministically and without walking off.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "pnlidar/sim/scenario.hpp"
#include "pnlidar/sim/simulator.hpp"

namespace pnlidar::sim {
namespace {

struct Excursion {
  double position = 0;  // m: farthest from the spot the scenario gives
  double heading = 0;   // rad: farthest turn from the given heading
  double depth = 0;     // m: range of the body box's extent along x
  double centroid = 0;  // m: farthest the centroid of the body's points gets from its first
};

Excursion over_a_minute(const std::string& motion, const std::string& kind) {
  const std::string yaml = "frames: 600\nidle_motion: " + motion +
                           "\nsensor: {model: vlp16, dropout_prob: 0}\npeople:\n  - {kind: " + kind +
                           ", at: [6, 0], heading: 180, height: 1.75}\n";
  Simulator simulator(parse_scenario(yaml, "idle.yaml"), 1);
  Frame frame;
  Excursion e;
  double depth_min = 1e9, depth_max = -1e9;
  std::array<float, 3> first{};
  for (std::size_t k = 0; k < 600; k += 5) {
    simulator.render(k, frame);
    const ObjectTruth& o = frame.objects.at(0);
    e.position = std::max(e.position, std::hypot(o.position.x - 6.0, o.position.y));
    e.heading = std::max(e.heading, std::abs(std::remainder(o.heading - std::numbers::pi, 2 * std::numbers::pi)));
    if (k == 0) first = o.centroid;
    e.centroid = std::max(e.centroid, double(std::hypot(o.centroid[0] - first[0], o.centroid[1] - first[1],
                                                        o.centroid[2] - first[2])));
    const double depth = o.body_box.max[0] - o.body_box.min[0];
    depth_min = std::min(depth_min, depth);
    depth_max = std::max(depth_max, depth);
  }
  e.depth = depth_max - depth_min;
  return e;
}

TEST(IdleMotion, ScenariosSwayByDefaultAndNameTheChoicesOnAnUnknownOne) {
  EXPECT_EQ(parse_scenario("frames: 1\n", "a.yaml").idle_motion, IdleMotion::sway);
  EXPECT_EQ(parse_scenario("frames: 1\nidle_motion: fidget\n", "a.yaml").idle_motion, IdleMotion::fidget);
  try {
    parse_scenario("frames: 1\nidle_motion: dance\n", "a.yaml");
    FAIL() << "accepted idle_motion: dance";
  } catch (const ScenarioError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("a.yaml:2:"), std::string::npos) << text;
    EXPECT_NE(text.find("fidget"), std::string::npos) << text;
  }
}

TEST(IdleMotion, SwayingPeopleStayOnTheirSpot) {
  const Excursion e = over_a_minute("sway", "standing");
  EXPECT_LT(e.position, 1e-9);
  EXPECT_LT(e.heading, 1e-9);
}

TEST(IdleMotion, FidgetingPeopleShiftTurnAndRaiseAHandButStayNearby) {
  const Excursion e = over_a_minute("fidget", "standing");
  EXPECT_GT(e.position, 0.08);  // weight shifts and steps
  EXPECT_LT(e.position, 0.30);  // never walking off: 15 cm steps and 5 cm shifts at most
  EXPECT_GT(e.heading, 0.2);
  EXPECT_LT(e.heading, 0.61);
  EXPECT_GT(e.depth, 0.05);     // turning and gesturing change the body's outline
  EXPECT_GT(e.centroid, 3 * over_a_minute("sway", "standing").centroid);
}

TEST(IdleMotion, FidgetingSittersStayInTheirChairAndTurnLess) {
  const Excursion e = over_a_minute("fidget", "sitting");
  EXPECT_LT(e.position, 1e-9);
  EXPECT_GT(e.heading, 0.05);
  EXPECT_LT(e.heading, 0.19);
  // Leaning and gesturing move the points a seated person shows.
  EXPECT_GT(e.centroid, 2 * over_a_minute("sway", "sitting").centroid) << e.centroid;
}

TEST(IdleMotion, FidgetingIsAFunctionOfTheFrame) {
  const std::string yaml =
      "frames: 300\nidle_motion: fidget\npeople:\n  - {kind: standing, at: [6, 0], heading: 180, height: 1.75}\n";
  Simulator a(parse_scenario(yaml, "a.yaml"), 1), b(parse_scenario(yaml, "a.yaml"), 1);
  Frame fa, fb;
  a.render(250, fa);
  for (std::size_t k : {10, 250}) b.render(k, fb);
  EXPECT_EQ(fa.objects.at(0).position.x, fb.objects.at(0).position.x);
  EXPECT_EQ(fa.objects.at(0).heading, fb.objects.at(0).heading);
  EXPECT_EQ(fa.points.size(), fb.points.size());
}

}  // namespace
}  // namespace pnlidar::sim
