#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry.hpp"
#include "pnlidar/sim/rng.hpp"
#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

using detail::Primitive;
using detail::Vector3;

const detail::Surface kSurface{};

double hit_distance(const Primitive& primitive, const Vector3& origin, const Vector3& direction) {
  double t = -1.0;
  if (!detail::intersect(primitive, origin, direction.normalized(), 1e-9, 1e9, t)) return -1.0;
  return t;
}

TEST(Intersect, EachShapeIsMetAtItsNearSurface) {
  const Vector3 origin{0.0, 0.0, 1.0};
  const Vector3 ahead{1.0, 0.0, 0.0};
  EXPECT_NEAR(hit_distance(detail::make_box({5, 0, 1}, {0.5, 1, 1}, 0.0, kSurface), origin, ahead), 4.5, 1e-12);
  // Turned by 45 degrees the box shows an edge: half diagonal of 0.5 x 0.5 is 0.3536.
  EXPECT_NEAR(hit_distance(detail::make_box({5, 0, 1}, {0.25, 0.25, 1}, std::numbers::pi / 4, kSurface), origin, ahead),
              5.0 - 0.25 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(hit_distance(detail::make_cylinder(7, 0, 0, 3, 0.4, kSurface), origin, ahead), 6.6, 1e-12);
  EXPECT_NEAR(hit_distance(detail::make_sphere({3, 0, 1}, 0.5, kSurface), origin, ahead), 2.5, 1e-12);
  EXPECT_NEAR(hit_distance(detail::make_ellipsoid({4, 0, 1}, {0.2, 0.6, 0.9}, 0.0, kSurface), origin, ahead), 3.8, 1e-12);
  // Yawed by 90 degrees the ellipsoid shows its long axis to the ray.
  EXPECT_NEAR(hit_distance(detail::make_ellipsoid({4, 0, 1}, {0.2, 0.6, 0.9}, std::numbers::pi / 2, kSurface), origin, ahead),
              3.4, 1e-9);
  EXPECT_NEAR(hit_distance(detail::make_capsule({2, 0, 0}, {2, 0, 2}, 0.1, kSurface), origin, ahead), 1.9, 1e-12);
}

TEST(Intersect, MissesBehindBesideAndBeyondTheLimit) {
  const Vector3 origin{0.0, 0.0, 1.0};
  const Vector3 ahead{1.0, 0.0, 0.0};
  EXPECT_LT(hit_distance(detail::make_sphere({-3, 0, 1}, 0.5, kSurface), origin, ahead), 0.0);
  EXPECT_LT(hit_distance(detail::make_cylinder(5, 1.0, 0, 3, 0.4, kSurface), origin, ahead), 0.0);
  // The capsule's axis ends below the ray, but its rounded end reaches it.
  EXPECT_NEAR(hit_distance(detail::make_capsule({2, 0, 0}, {2, 0, 0.95}, 0.1, kSurface), origin, ahead),
              2.0 - std::sqrt(0.01 - 0.0025), 1e-9);
  EXPECT_LT(hit_distance(detail::make_capsule({2, 0, 0}, {2, 0, 0.85}, 0.1, kSurface), origin, ahead), 0.0);
  double t = 0.0;
  EXPECT_FALSE(detail::intersect(detail::make_sphere({3, 0, 1}, 0.5, kSurface), origin, ahead, 1e-9, 2.0, t));
}

TEST(Intersect, CylinderCapsAndBoxTopsAreHitFromAbove) {
  const Vector3 above{5.0, 0.0, 3.0};
  const Vector3 down{0.0, 0.0, -1.0};
  EXPECT_NEAR(hit_distance(detail::make_cylinder(5, 0, 0, 1, 0.3, kSurface), above, down), 2.0, 1e-12);
  EXPECT_NEAR(hit_distance(detail::make_box({5, 0, 0.5}, {1, 1, 0.5}, 0.3, kSurface), above, down), 2.0, 1e-12);
  const Vector3 top = detail::surface_normal(detail::make_cylinder(5, 0, 0, 1, 0.3, kSurface), {5.1, 0, 1});
  EXPECT_NEAR(top.z(), 1.0, 1e-12);
}

// Every ray that meets a primitive must lie inside its horizontal extent: the binning relies
// on it to skip primitives safely.
TEST(HorizontalExtent, ContainsEveryRayThatHits) {
  SplitMix64 rng(42);
  const detail::Surface s{};
  const Primitive shapes[] = {
      detail::make_box({4, 1, 1}, {0.8, 0.2, 1}, 0.7, s), detail::make_cylinder(-3, 2, 0, 2, 0.5, s),
      detail::make_capsule({2, -2, 0.2}, {2.6, -1.5, 1.4}, 0.08, s),
      detail::make_ellipsoid({-1, -3, 1}, {0.15, 0.3, 0.4}, 2.0, s), detail::make_sphere({0, 5, 1.5}, 0.2, s)};
  const Vector3 origin{0.0, 0.0, 0.8};
  for (const Primitive& shape : shapes) {
    const detail::HorizontalExtent extent = detail::horizontal_extent(shape, 0.0, 0.0);
    ASSERT_FALSE(extent.surrounds_viewpoint);
    int hits = 0;
    for (int i = 0; i < 200000; ++i) {
      const double azimuth = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const double elevation = rng.uniform(-0.5, 0.5);
      const Vector3 direction{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                              std::sin(elevation)};
      double t = 0.0;
      if (!detail::intersect(shape, origin, direction, 1e-9, 100.0, t)) continue;
      ++hits;
      const double offset = std::remainder(azimuth - extent.azimuth_centre, 2.0 * std::numbers::pi);
      ASSERT_GE(offset, -extent.azimuth_below - 1e-9);
      ASSERT_LE(offset, extent.azimuth_above + 1e-9);
      const double horizontal = t * std::cos(elevation);
      ASSERT_GE(horizontal, extent.nearest - 1e-9);
      ASSERT_LE(horizontal, extent.farthest + 1e-9);
    }
    EXPECT_GT(hits, 20);
  }
}

TEST(Scene, FloorLiesAtMinusMountHeightInTheSensorFrame) {
  Simulator simulator(testing::inline_scenario("objects: []\n"), 3);
  Frame frame;
  simulator.render(0, frame);
  ASSERT_GT(frame.points.size(), 7 * 1800 * 9 / 10);  // the 8 downward rings, minus dropouts
  const double sigma = simulator.sensor().range_noise_sigma;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    ASSERT_EQ(frame.point_class[i], static_cast<std::uint8_t>(PointClass::floor));
    ASSERT_LT(frame.points[i].ring, 8);
    // Range noise along a beam at most 15 degrees down moves z by at most sin(15) of it.
    ASSERT_NEAR(frame.points[i].z, -0.8, 5.0 * sigma * std::sin(15.0 * std::numbers::pi / 180.0) + 1e-4);
  }
}

const char* kStandingPerson =
    "people:\n  - {kind: standing, at: [10, 0], heading: 180, height: 1.75}\n";

std::string without_noise(const std::string& body) {
  return "frames: 1\nsensor: {model: vlp16, range_noise_sigma: 0, dropout_prob: 0}\n" + body;
}

TEST(Scene, PersonAtTenMetresReturnsPointsAtTenMetresWithinNoise) {
  Simulator exact(parse_scenario(without_noise(kStandingPerson), "exact.yaml"), 1);
  Simulator noisy(parse_scenario("frames: 1\nsensor: {model: vlp16, dropout_prob: 0}\n" +
                                     std::string(kStandingPerson), "noisy.yaml"), 1);
  Frame a;
  Frame b;
  exact.render(0, a);
  noisy.render(0, b);
  ASSERT_EQ(a.points.size(), b.points.size());  // noise moves points but adds or drops none
  double nearest = 1e9;
  double sum_squares = 0.0;
  int person_points = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (a.instance[i] != 1) continue;
    ASSERT_EQ(b.instance[i], 1);
    ++person_points;
    const double range = testing::horizontal_range(a.points[i]);
    nearest = std::min(nearest, range);
    // The body is about 0.25 m deep and 0.5 m wide around its centre line.
    ASSERT_GT(range, 10.0 - 0.3);
    ASSERT_LT(range, 10.0 + 0.3);
    const auto& p = a.points[i];
    const auto& q = b.points[i];
    const double error = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z) - std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    ASSERT_LT(std::abs(error), 6.0 * 0.015);
    sum_squares += error * error;
  }
  ASSERT_GT(person_points, 30);  // 5 rings reach a person at 10 m, 7 to 13 columns each
  EXPECT_LT(nearest, 9.95);      // the front of the torso
  const double rms = std::sqrt(sum_squares / person_points);
  EXPECT_GT(rms, 0.010);
  EXPECT_LT(rms, 0.020);
}

TEST(Scene, PillarBetweenSensorAndPersonHidesThePerson) {
  Simulator open_view(parse_scenario(without_noise(kStandingPerson), "open.yaml"), 1);
  Simulator blocked(parse_scenario(without_noise(std::string(kStandingPerson) +
                                                 "objects:\n  - {type: pillar, at: [5, 0], radius: 0.5}\n"),
                                   "pillar.yaml"),
                    1);
  Frame seen;
  Frame hidden;
  open_view.render(0, seen);
  blocked.render(0, hidden);
  const ObjectTruth* visible = testing::find_object(seen, 1);
  const ObjectTruth* occluded = testing::find_object(hidden, 1);
  ASSERT_NE(visible, nullptr);
  ASSERT_NE(occluded, nullptr);
  EXPECT_GT(visible->num_points, 30u);
  EXPECT_EQ(visible->visibility, Visibility::visible);
  EXPECT_EQ(occluded->num_points, 0u);
  EXPECT_EQ(occluded->visibility, Visibility::hidden);
  // The beams that would have reached the person are the same either way.
  EXPECT_EQ(occluded->unoccluded_rays, visible->unoccluded_rays);
  for (std::size_t i = 0; i < hidden.points.size(); ++i) ASSERT_NE(hidden.instance[i], 1);
}

TEST(Scene, LowWallLeavesOnlyTheHeadAndMarksThePersonPartiallyVisible) {
  Simulator simulator(parse_scenario(without_noise(std::string(kStandingPerson) +
                                                   "objects:\n  - {type: box, at: [5, 0], size: [0.2, 3], height: 1.2}\n"),
                                     "wall.yaml"),
                      1);
  Frame frame;
  simulator.render(0, frame);
  const ObjectTruth* person = testing::find_object(frame, 1);
  ASSERT_NE(person, nullptr);
  EXPECT_GT(person->num_points, 0u);
  EXPECT_LT(2 * person->num_points, person->unoccluded_rays);
  EXPECT_EQ(person->visibility, Visibility::partial);
  EXPECT_GT(person->hit_box.min[2], 1.5f - 0.8f);  // only points above 1.5 m over the floor
}

TEST(Scene, GlassLetsMostBeamsThroughAndReturnsTheRestWeakly) {
  const std::string glass =
      "objects:\n  - {type: glass, from: [5, -3], to: [5, 3], height: 3}\n"
      "  - {type: wall, from: [9, -6], to: [9, 6], height: 3}\n";
  Simulator simulator(parse_scenario(without_noise(glass), "glass.yaml"), 1);
  Frame frame;
  simulator.render(0, frame);
  int glass_points = 0;
  int wall_points = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const SimPoint& p = frame.points[i];
    // Beams nearly square to the pane (|azimuth| < 20 deg) that reach the wall below its top.
    if (p.x <= 0.0f || std::abs(std::atan2(p.y, p.x)) > 0.35 || p.ring < 8 || p.ring > 13) continue;
    if (frame.point_class[i] == static_cast<std::uint8_t>(PointClass::glass)) {
      ++glass_points;
      EXPECT_LT(p.intensity, 20.0f);
    } else if (frame.point_class[i] == static_cast<std::uint8_t>(PointClass::wall)) {
      ++wall_points;
    }
  }
  ASSERT_GT(glass_points + wall_points, 500);
  const double through = static_cast<double>(wall_points) / (glass_points + wall_points);
  EXPECT_NEAR(through, 0.8, 0.06);  // the built-in glass transmits 80 %
}

}  // namespace
}  // namespace pnlidar::sim
