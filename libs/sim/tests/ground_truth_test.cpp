#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "test_support.hpp"

namespace pnlidar::sim {
namespace {

bool inside(const Box3f& box, const SimPoint& p, float margin) {
  return p.x >= box.min[0] - margin && p.x <= box.max[0] + margin && p.y >= box.min[1] - margin &&
         p.y <= box.max[1] + margin && p.z >= box.min[2] - margin && p.z <= box.max[2] + margin;
}

// Every label in a frame must agree with every other: per-point instances and classes with
// the object list and the static object table.
void expect_consistent(const Simulator& simulator, const Frame& frame) {
  ASSERT_EQ(frame.instance.size(), frame.points.size());
  ASSERT_EQ(frame.point_class.size(), frame.points.size());
  ASSERT_EQ(frame.static_object.size(), frame.points.size());
  std::map<std::int32_t, const ObjectTruth*> objects;
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    if (i > 0) ASSERT_LT(frame.objects[i - 1].id, frame.objects[i].id);
    objects[frame.objects[i].id] = &frame.objects[i];
  }
  const float noise_margin = static_cast<float>(7.0 * simulator.sensor().range_noise_sigma + 0.01);
  std::map<std::int32_t, std::uint32_t> counts;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const std::int32_t id = frame.instance[i];
    const auto point_class = static_cast<PointClass>(frame.point_class[i]);
    if (id == 0) {
      const std::uint16_t index = frame.static_object[i];
      ASSERT_GE(index, 1);
      ASSERT_LE(index, simulator.static_objects().size());
      ASSERT_EQ(point_class, simulator.static_objects()[index - 1].point_class);
      continue;
    }
    ASSERT_EQ(frame.static_object[i], 0);
    ASSERT_TRUE(objects.count(id)) << "points of object " << id << " which is not listed";
    const ObjectTruth& object = *objects[id];
    ASSERT_EQ(point_class, object.object_class == ObjectClass::pedestrian ? PointClass::pedestrian
                                                                          : PointClass::trolley);
    ASSERT_TRUE(inside(object.hit_box, frame.points[i], 0.0f)) << "object " << id;
    ASSERT_TRUE(inside(object.body_box, frame.points[i], noise_margin)) << "object " << id;
    ++counts[id];
  }
  for (const ObjectTruth& object : frame.objects) {
    EXPECT_EQ(object.num_points, counts[object.id]) << "object " << object.id;
    EXPECT_LE(object.num_points, object.unoccluded_rays) << "object " << object.id;
    EXPECT_EQ(object.visibility == Visibility::hidden, object.num_points == 0);
    if (object.num_points > 0) {
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(object.centroid[axis], object.hit_box.min[axis]);
        EXPECT_LE(object.centroid[axis], object.hit_box.max[axis]);
      }
    }
  }
}

TEST(GroundTruth, LabelsAgreeInTheTinyRoom) {
  Simulator simulator(testing::load_named("tiny.yaml"), 3);
  Frame frame;
  for (std::size_t k = 0; k < simulator.frame_count(); k += 5) {
    simulator.render(k, frame);
    SCOPED_TRACE("frame " + std::to_string(k));
    expect_consistent(simulator, frame);
    ASSERT_EQ(frame.objects.size(), 3u);
    for (const ObjectTruth& object : frame.objects) EXPECT_GT(object.num_points, 20u);
  }
}

TEST(GroundTruth, LabelsAgreeInTheCrowdedAtriumWithTrolleysAndAMovingRobot) {
  for (const char* name : {"atrium_stationary.yaml", "atrium_moving.yaml"}) {
    SCOPED_TRACE(name);
    Simulator simulator(testing::load_named(name), 11);
    Frame frame;
    bool saw_trolley_points = false;
    for (std::size_t k : {0u, 1234u, 4321u}) {
      simulator.render(k, frame);
      expect_consistent(simulator, frame);
      for (const ObjectTruth& object : frame.objects) {
        saw_trolley_points |= object.object_class == ObjectClass::trolley && object.num_points > 0;
      }
    }
    EXPECT_TRUE(saw_trolley_points);
  }
}

TEST(GroundTruth, WalkersReportTheVelocityTheirPositionsShow) {
  Simulator simulator(testing::load_named("two_people_crossing.yaml"), 1);
  Frame before;
  Frame after;
  simulator.render(20, before);
  simulator.render(21, after);
  const ObjectTruth* a = testing::find_object(before, 1);
  const ObjectTruth* b = testing::find_object(after, 1);
  ASSERT_TRUE(a && b);
  const double dt = after.stamp - before.stamp;
  EXPECT_NEAR((b->position.x - a->position.x) / dt, a->velocity.x, 1e-6);
  EXPECT_NEAR((b->position.y - a->position.y) / dt, a->velocity.y, 1e-6);
  EXPECT_NEAR(a->velocity.x, -1.4035, 1e-9);  // straight at the sensor
  EXPECT_NEAR(a->heading, std::numbers::pi, 1e-9);
}

TEST(GroundTruth, GroupsShareAGroupNumberAndWalkSideBySide) {
  Simulator simulator(testing::load_named("atrium_stationary.yaml"), 1);
  const std::vector<PersonSpec>& people = simulator.people();
  std::map<int, std::vector<std::int32_t>> groups;
  for (std::size_t i = 0; i < people.size(); ++i) {
    if (people[i].group > 0) groups[people[i].group].push_back(static_cast<std::int32_t>(i + 1));
  }
  ASSERT_EQ(groups.size(), 3u);
  Frame frame;
  simulator.render(100, frame);
  for (const auto& [group, ids] : groups) {
    const ObjectTruth* first = testing::find_object(frame, ids.front());
    const ObjectTruth* second = testing::find_object(frame, ids[1]);
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->group, group);
    const double apart = std::hypot(first->position.x - second->position.x, first->position.y - second->position.y);
    EXPECT_GT(apart, 0.5);
    EXPECT_LT(apart, 0.8);
  }
}

}  // namespace
}  // namespace pnlidar::sim
