#include <gtest/gtest.h>

#include <cstring>

#include "pnlidar/sim/rng.hpp"
#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

bool same_points(const Frame& a, const Frame& b) {
  return a.points.size() == b.points.size() &&
         std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(SimPoint)) == 0 &&
         a.instance == b.instance && a.point_class == b.point_class && a.static_object == b.static_object;
}

bool same_objects(const Frame& a, const Frame& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectTruth& x = a.objects[i];
    const ObjectTruth& y = b.objects[i];
    if (x.id != y.id || x.num_points != y.num_points || x.unoccluded_rays != y.unoccluded_rays ||
        x.visibility != y.visibility || std::memcmp(&x.hit_box, &y.hit_box, sizeof(Box3f)) != 0 ||
        std::memcmp(&x.body_box, &y.body_box, sizeof(Box3f)) != 0 || x.position.x != y.position.x ||
        x.position.y != y.position.y || x.velocity.x != y.velocity.x) {
      return false;
    }
  }
  return true;
}

TEST(Rng, SplitMix64MatchesTheReferenceSequence) {
  SplitMix64 rng(0);
  // First outputs of Vigna's splitmix64.c seeded with 0.
  EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.next(), 0x06c45d188009454fULL);
}

TEST(Rng, NormalDrawsHaveUnitVarianceAndReproduce) {
  SplitMix64 a(99);
  SplitMix64 b(99);
  double sum = 0.0;
  double squares = 0.0;
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    sum += x;
    squares += x * x;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.01);
  EXPECT_NEAR(squares / kDraws, 1.0, 0.015);
}

TEST(Determinism, SameScenarioAndSeedGiveBitIdenticalFrames) {
  Simulator first(testing::load_named("tiny.yaml"), 1234);
  Simulator second(testing::load_named("tiny.yaml"), 1234);
  Frame a;
  Frame b;
  for (std::size_t k = 0; k < first.frame_count(); k += 4) {
    first.render(k, a);
    second.render(k, b);
    ASSERT_TRUE(same_points(a, b)) << "frame " << k;
    ASSERT_TRUE(same_objects(a, b)) << "frame " << k;
    ASSERT_EQ(a.stamp, b.stamp);
  }
}

TEST(Determinism, DifferentSeedsGiveDifferentNoiseOnTheSameWorld) {
  Simulator first(testing::load_named("tiny.yaml"), 1);
  Simulator second(testing::load_named("tiny.yaml"), 2);
  Frame a;
  Frame b;
  first.render(5, a);
  second.render(5, b);
  EXPECT_FALSE(same_points(a, b));
  // The world is the same: the same people stand in the same places.
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].position.x, b.objects[i].position.x);
    EXPECT_EQ(std::memcmp(&a.objects[i].body_box, &b.objects[i].body_box, sizeof(Box3f)), 0);
  }
  // Noise, not geometry: point counts differ by a few dropouts only.
  const double ratio = static_cast<double>(a.points.size()) / static_cast<double>(b.points.size());
  EXPECT_NEAR(ratio, 1.0, 0.01);
}

TEST(Determinism, AnyFrameRendersTheSameWhateverWasRenderedBefore) {
  Simulator in_order(testing::load_named("tiny.yaml"), 77);
  Simulator random_access(testing::load_named("tiny.yaml"), 77);
  std::vector<Frame> sequential(in_order.frame_count());
  for (std::size_t k = 0; k < in_order.frame_count(); ++k) in_order.render(k, sequential[k]);
  Frame frame;
  for (std::size_t k : {13u, 2u, 19u, 13u, 0u, 7u}) {
    random_access.render(k, frame);
    ASSERT_TRUE(same_points(frame, sequential[k])) << "frame " << k;
    ASSERT_TRUE(same_objects(frame, sequential[k])) << "frame " << k;
  }
}

TEST(Determinism, MovingRobotFramesAndOdometryAreRandomAccessToo) {
  Simulator first(testing::load_named("atrium_moving.yaml"), 5);
  Simulator second(testing::load_named("atrium_moving.yaml"), 5);
  Frame a;
  Frame b;
  first.render(300, a);
  first.render(301, a);
  second.render(301, b);
  ASSERT_TRUE(same_points(a, b));
  EXPECT_EQ(a.odom_pose.x, b.odom_pose.x);
  EXPECT_EQ(a.odom_pose.yaw, b.odom_pose.yaw);
  EXPECT_EQ(first.odom_pose(5000).x, second.odom_pose(5000).x);
}

TEST(Determinism, RenderingPastTheEndThrows) {
  Simulator simulator(testing::load_named("tiny.yaml"), 1);
  Frame frame;
  EXPECT_THROW(simulator.render(simulator.frame_count(), frame), std::out_of_range);
}

}  // namespace
}  // namespace pnlidar::sim
