// sources.pcd and sinks.pcd through the stage harness, loading the built plugin.

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pnlidar/io/pcd_scan.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"
#include "test_files.h"

namespace pnlidar {
namespace {

using ::testing::HasSubstr;
using pcd::testing::read_text;
using pcd::testing::ScratchDir;

std::string source_yaml(const std::filesystem::path& path, const std::string& extra = "") {
  return "type: sources.pcd\nparams: {path: '" + path.string() + "'" + extra + "}\n";
}

// The message of the error the next frame fails with.
std::string error_of_run(testing::StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// Two people (ids 3 and 8) and the static scene, plus objects the sink must leave out.
struct Frame {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  std::shared_ptr<GroundTruth> truth = std::make_shared<GroundTruth>();
};

Frame make_frame(std::uint64_t sequence, double stamp) {
  Frame f;
  f.cloud->header.sequence = sequence;
  f.cloud->header.stamp = stamp;
  f.cloud->has_ring = true;
  f.cloud->has_time = true;
  auto add = [&](float x, float y, float z, std::int32_t id, std::uint8_t cls) {
    f.cloud->points.push_back(Point{x, y, z, float(f.cloud->points.size() % 256), 0.0001f * float(f.cloud->points.size()),
                                    std::uint16_t(f.cloud->points.size() % 16), 0});
    f.truth->point_instance.push_back(id);
    f.truth->point_class.push_back(cls);
  };
  for (int i = 0; i < 12; ++i) add(3.0f + 0.03f * float(i), 1.0f + 0.011f * float(i), -0.7f + 0.15f * float(i), 3, 1);
  for (int i = 0; i < 9; ++i) add(6.123457f + 0.05f * float(i), -2.0f - 0.02f * float(i), -0.6f + 0.2f * float(i), 8, 1);
  for (int i = 0; i < 30; ++i) add(-10.0f + 0.7f * float(i), 8.0f, -0.8f, 0, 0);
  f.truth->header = f.cloud->header;
  auto object = [&](std::int32_t id, std::uint32_t points, int visibility) {
    ObjectTruth o;
    o.id = id;
    o.cls = "pedestrian";
    o.visibility = visibility;
    o.point_count = points;
    bool any = false;
    for (std::size_t i = 0; i < f.cloud->points.size(); ++i) {
      if (f.truth->point_instance[i] != id) continue;
      const Point& p = f.cloud->points[i];
      const float xyz[3] = {p.x, p.y, p.z};
      for (int a = 0; a < 3; ++a) {
        o.box.min[std::size_t(a)] = any ? std::min(o.box.min[std::size_t(a)], xyz[a]) : xyz[a];
        o.box.max[std::size_t(a)] = any ? std::max(o.box.max[std::size_t(a)], xyz[a]) : xyz[a];
        o.centroid[std::size_t(a)] += xyz[a] / float(points ? points : 1);
      }
      any = true;
    }
    f.truth->objects.push_back(o);
  };
  object(3, 12, 0);
  object(8, 9, 1);
  object(11, 0, 1);   // no points: not written
  object(12, 0, 2);   // not seen: not written
  return f;
}

void run_sink(const std::filesystem::path& out, const std::string& params, const std::vector<Frame>& frames) {
  testing::StageHarness sink("type: sinks.pcd\nparams: {" + params + "}\n", {}, out);
  for (const Frame& f : frames) {
    sink.push("cloud", f.cloud);
    sink.push("truth", f.truth);
    sink.run();
  }
  sink.close();
}

TEST(PcdStages, SinkThenSourceGivesTheSamePointsAndLabels) {
  ScratchDir out;
  const Frame f0 = make_frame(0, 10.0), f1 = make_frame(1, 10.1);
  run_sink(out.path(), "", {f0, f1});

  ASSERT_TRUE(std::filesystem::exists(out / "pcd/000000.pcd"));
  const std::string labels = read_text(out / "pcd/label/000001.txt");
  // Two lines, L-CAS columns, objects without points or unseen left out.
  EXPECT_EQ(std::count(labels.begin(), labels.end(), '\n'), 2);
  EXPECT_THAT(labels, ::testing::StartsWith("pedestrian 3.165 1.0605 0.125 3 1 -0.7 3.33 1.121 0.95 0\n"));
  EXPECT_THAT(labels, HasSubstr("pedestrian 6.32346 -2.08 0.2 6.12346 -2.16 -0.6 6.52346 -2 1 1\n"));

  testing::StageHarness src(source_yaml(out / "pcd"));
  for (const Frame* f : {&f0, &f1}) {
    ASSERT_TRUE(src.run());
    auto cloud = src.output<PointCloud>("cloud");
    auto truth = src.output<GroundTruth>("truth");
    ASSERT_TRUE(cloud && truth);
    EXPECT_EQ(cloud->header.sequence, f->cloud->header.sequence);
    ASSERT_EQ(cloud->points.size(), f->cloud->points.size());
    EXPECT_TRUE(cloud->has_ring && cloud->has_time);
    for (std::size_t i = 0; i < cloud->points.size(); ++i) {
      const Point &a = cloud->points[i], &b = f->cloud->points[i];
      EXPECT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z && a.intensity == b.intensity && a.time == b.time &&
                  a.ring == b.ring)
          << "point " << i;
    }
    EXPECT_EQ(truth->point_instance, f->truth->point_instance);
    EXPECT_EQ(truth->point_class, f->truth->point_class);
    ASSERT_EQ(truth->objects.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const ObjectTruth &a = truth->objects[k], &b = f->truth->objects[k];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.cls, b.cls);
      EXPECT_EQ(a.visibility, b.visibility);
      EXPECT_EQ(a.point_count, b.point_count);
      for (std::size_t d = 0; d < 3; ++d) {
        // Six significant digits, as the annotation tool wrote them.
        EXPECT_NEAR(a.box.min[d], b.box.min[d], 1e-5 * std::max(1.0f, std::fabs(b.box.min[d])));
        EXPECT_NEAR(a.box.max[d], b.box.max[d], 1e-5 * std::max(1.0f, std::fabs(b.box.max[d])));
        EXPECT_NEAR(a.centroid[d], b.centroid[d], 1e-5 * std::max(1.0f, std::fabs(b.centroid[d])));
      }
    }
  }
  EXPECT_FALSE(src.run());  // two files, then the end
}

TEST(PcdStages, StampNamingKeepsStampsExactly) {
  ScratchDir out;
  const Frame f = make_frame(5, 1464001237.670017);
  run_sink(out.path(), "naming: stamp, dir: lcas", {f});
  ASSERT_TRUE(std::filesystem::exists(out / "lcas/1464001237.670017000.pcd"));
  ASSERT_TRUE(std::filesystem::exists(out / "lcas/label/1464001237.670017000.txt"));
  testing::StageHarness src(source_yaml(out / "lcas"));
  ASSERT_TRUE(src.run());
  EXPECT_EQ(src.output<PointCloud>("cloud")->header.stamp, 1464001237.670017);
  EXPECT_EQ(src.output<GroundTruth>("truth")->objects.size(), 2u);
}

TEST(PcdStages, SinkRefusesTwoFramesWithOneName) {
  ScratchDir out;
  testing::StageHarness sink("type: sinks.pcd", {}, out.path());
  const Frame f = make_frame(7, 0.0);
  sink.push("cloud", f.cloud);
  sink.run();
  sink.push("cloud", f.cloud);
  const std::string error = error_of_run(sink);
  EXPECT_THAT(error, HasSubstr("two frames map to"));
  EXPECT_THAT(error, HasSubstr("000007.pcd"));
}

TEST(PcdStages, SinkWithoutOutputFolderWritesNothing) {
  testing::StageHarness sink("type: sinks.pcd");
  const Frame f = make_frame(0, 0.0);
  sink.push("cloud", f.cloud);
  EXPECT_NO_THROW(sink.run());
}

TEST(PcdStages, SinkRejectsPerPointTruthOfAnotherSize) {
  ScratchDir out;
  testing::StageHarness sink("type: sinks.pcd", {}, out.path());
  Frame f = make_frame(0, 0.0);
  f.truth->point_instance.pop_back();
  sink.push("cloud", f.cloud);
  sink.push("truth", f.truth);
  EXPECT_THROW(sink.run(), std::exception);
}

// An L-CAS style folder: timestamp names, labels in label/, some frames unlabelled.
struct LcasFolder {
  ScratchDir dir;
  LcasFolder() {
    pcd::Scan s;
    for (int i = 0; i < 10; ++i) s.points.push_back({1.0f + 0.1f * float(i), 0.0f, 0.0f, 5.0f, 0, 0});
    for (const char* stamp : {"1464001237.670017000", "1464001237.770017000", "1464001237.870017000"})
      dir.write(std::string(stamp) + ".pcd", pcd::encode_pcd_binary(s));
    dir.write("label/1464001237.670017000.txt", "pedestrian 1.45 0 0 1 -0.1 -0.1 1.4 0.1 0.1 0\n");
    dir.write("label/1464001237.870017000.txt", "");
  }
};

TEST(PcdStages, ReadsAnLcasFolderWithStampsAndLabels) {
  LcasFolder lcas;
  testing::StageHarness src(source_yaml(lcas.dir.path(), ", sensor: vlp16"));
  ASSERT_TRUE(src.run());
  auto cloud = src.output<PointCloud>("cloud");
  EXPECT_DOUBLE_EQ(cloud->header.stamp, 1464001237.670017);
  EXPECT_EQ(cloud->header.sequence, 0u);
  EXPECT_EQ(cloud->header.sensor, "vlp16");
  EXPECT_FALSE(cloud->has_ring);
  auto truth = src.output<GroundTruth>("truth");
  ASSERT_TRUE(truth);
  ASSERT_EQ(truth->objects.size(), 1u);
  EXPECT_EQ(truth->objects[0].id, 0);
  EXPECT_EQ(truth->objects[0].point_count, 5u);  // x = 1.0 .. 1.4 in the box
  EXPECT_TRUE(truth->point_instance.empty());

  ASSERT_TRUE(src.run());  // no label file: no truth that frame
  EXPECT_EQ(src.output<PointCloud>("cloud")->header.sequence, 1u);
  EXPECT_FALSE(src.output<GroundTruth>("truth"));
  ASSERT_TRUE(src.run());  // an empty label file: labelled, nobody there
  ASSERT_TRUE(src.output<GroundTruth>("truth"));
  EXPECT_TRUE(src.output<GroundTruth>("truth")->objects.empty());
  EXPECT_FALSE(src.run());
}

TEST(PcdStages, RequiredLabelsMissingIsAnErrorNamingTheFile) {
  LcasFolder lcas;
  testing::StageHarness src(source_yaml(lcas.dir.path(), ", labels: required"));
  ASSERT_TRUE(src.run());
  EXPECT_THAT(error_of_run(src), HasSubstr("label/1464001237.770017000.txt: no label file"));
}

TEST(PcdStages, LabelsNoneAndAWindowOfFrames) {
  LcasFolder lcas;
  testing::StageHarness src(source_yaml(lcas.dir.path(), ", labels: none, first: 1, frames: 1"));
  ASSERT_TRUE(src.run());
  EXPECT_DOUBLE_EQ(src.output<PointCloud>("cloud")->header.stamp, 1464001237.770017);
  EXPECT_EQ(src.output<PointCloud>("cloud")->header.sequence, 1u);
  EXPECT_FALSE(src.output<GroundTruth>("truth"));
  EXPECT_FALSE(src.run());
}

TEST(PcdStages, LoopingKeepsSequencesAndStampsIncreasing) {
  LcasFolder lcas;
  testing::StageHarness src(source_yaml(lcas.dir.path(), ", loop: true"));
  std::uint64_t last_seq = 0;
  double last_stamp = 0;
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(src.run());
    const FrameHeader& h = src.output<PointCloud>("cloud")->header;
    if (i > 0) {
      EXPECT_EQ(h.sequence, last_seq + 1) << i;
      EXPECT_NEAR(h.stamp - last_stamp, 0.1, 1e-6) << i;
    }
    last_seq = h.sequence;
    last_stamp = h.stamp;
  }
}

TEST(PcdStages, ALabelLineWithTenColumnsNamesFileAndLine) {
  LcasFolder lcas;
  lcas.dir.write("label/1464001237.670017000.txt", "pedestrian 1.45 0 0 1 -0.1 -0.1 1.4 0.1 0.1\n");
  testing::StageHarness src(source_yaml(lcas.dir.path()));
  EXPECT_THAT(error_of_run(src), HasSubstr("label/1464001237.670017000.txt:1: expected 11 columns"));
}

TEST(PcdStages, ACorruptPcdNamesFileAndLine) {
  LcasFolder lcas;
  lcas.dir.write("1464001237.770017000.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n");
  testing::StageHarness src(source_yaml(lcas.dir.path()));
  ASSERT_TRUE(src.run());
  EXPECT_THAT(error_of_run(src), HasSubstr("1464001237.770017000.pcd:4: TYPE has 2 values but FIELDS names 3"));
}

TEST(PcdStages, NonFinitePointsAreDropped) {
  ScratchDir dir;
  dir.write("000000.pcd", pcd::testing::ascii_header("x y z intensity", "4 4 4 4", "F F F F", 4) +
                              "1 2 3 10\nnan 2 3 10\n4 inf 6 10\n7 8 9 nan\n");
  testing::StageHarness src(source_yaml(dir.path()));
  ASSERT_TRUE(src.run());
  auto cloud = src.output<PointCloud>("cloud");
  ASSERT_EQ(cloud->points.size(), 2u);
  EXPECT_EQ(cloud->points[1].x, 7.0f);
  EXPECT_EQ(cloud->points[1].intensity, 0.0f);  // a NaN intensity becomes 0; the point stays
}

TEST(PcdStages, BadPathsAndWindowsAreConfigurationErrors) {
  ScratchDir dir;
  EXPECT_THROW(testing::StageHarness(source_yaml(dir / "nowhere")), std::exception);
  LcasFolder lcas;
  try {
    testing::StageHarness src(source_yaml(lcas.dir.path(), ", first: 3"));
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("first is 3 but"));
  }
  std::filesystem::remove_all(lcas.dir / "label");
  EXPECT_THROW(testing::StageHarness(source_yaml(lcas.dir.path(), ", labels: required")), std::exception);
}

}  // namespace
}  // namespace pnlidar
