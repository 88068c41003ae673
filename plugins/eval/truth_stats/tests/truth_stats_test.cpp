#include <gtest/gtest.h>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "core/truth_stats.h"

namespace pnlidar {
namespace {

TEST(TruthStats, SortsPeopleIntoRangeBands) {
  eval::TruthStats s;
  s.add_frame(100);
  s.add_person(3.0, 400);
  s.add_person(9.99, 200);
  s.add_person(10.0, 60);
  s.add_person(25.0, 8);
  s.add_person(26.0, 0);  // not seen: not counted
  EXPECT_EQ(s.band(0).observations, 2u);
  EXPECT_DOUBLE_EQ(s.band(0).mean_points(), 300.0);
  EXPECT_EQ(s.band(1).points_min, 60u);
  EXPECT_EQ(s.band(2).observations, 1u);
  EXPECT_DOUBLE_EQ(s.mean_people_per_frame(), 4.0);
}

TEST(TruthStatsStage, CountsOnlyTheConfiguredClass) {
  testing::StageHarness h("type: eval.truth_stats");
  auto cloud = std::make_shared<PointCloud>();
  cloud->points.resize(50);
  auto truth = std::make_shared<GroundTruth>();
  ObjectTruth person;
  person.cls = "pedestrian";
  person.centroid = {12.0f, 5.0f, 0.0f};  // 13 m
  person.point_count = 42;
  ObjectTruth trolley = person;
  trolley.cls = "trolley";
  truth->objects = {person, trolley};
  h.push("cloud", cloud);
  h.push("truth", truth);
  h.run();
  auto m = h.metrics()["stage"];
  EXPECT_EQ(m["kind"], "truth_stats");
  EXPECT_EQ(m["bands"]["10-20"]["observations"], 1);
  EXPECT_EQ(m["bands"]["10-20"]["max_points"], 42);
  EXPECT_EQ(m["bands"]["0-10"]["observations"], 0);
  EXPECT_DOUBLE_EQ(m["points_per_frame"].get<double>(), 50.0);
}

}  // namespace
}  // namespace pnlidar
