// sources.kitti and sinks.kitti_labels through the stage harness, loading the built plugin.

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/kitti_boxes.h"
#include "kitti_test_data.h"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using kitti::testing::ScratchDir;

std::string source_yaml(const fs::path& root, const std::string& extra = "") {
  return "type: sources.kitti\nparams: {root: '" + root.string() + "'" + extra + "}\n";
}

std::string error_of_run(testing::StageHarness& h) {
  try {
    h.run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// Frame 3: a pedestrian 10 m ahead holding 4 points, a car 20 m ahead holding none, a
// DontCare region and one background point.
struct KittiRoot {
  ScratchDir dir;
  kitti::KittiCalib calib = kitti::parse_kitti_calib(kitti::testing::calib_text(), "c");
  KittiRoot() {
    const std::string pedestrian = "Pedestrian 0.00 0 0.00 500 150 560 300 1.80 0.60 1.00 0.00 1.60 10.00 -1.57\n";
    dir.write("label_2/000003.txt",
              pedestrian + "Car 0.50 2 0.00 300 170 400 220 1.50 1.70 4.00 0.00 1.60 20.00 0.00\n"
                           "DontCare -1 -1 -10 503.89 169.71 590.61 190.13 -1 -1 -1 -1000 -1000 -1000 -10\n");
    dir.write("calib/000003.txt", kitti::testing::calib_text());
    const auto box = kitti::camera_to_lidar(kitti::parse_kitti_labels(pedestrian, "p")[0], calib);
    std::vector<kitti::VeloPoint> points;
    for (int i = 0; i < 4; ++i)
      points.push_back({float(box.centre[0]) + 0.1f * float(i), float(box.centre[1]), float(box.centre[2]), 0.5f});
    points.push_back({-30, 4, 1, 1.5f});  // reflectance above 1 is clamped
    dir.write("velodyne/000003.bin", kitti::testing::bin_of(points));
    dir.write("velodyne/000004.bin", kitti::testing::bin_of({{1, 2, 3, 0}}));  // no label: no truth
  }
};

TEST(KittiStages, ReadsScansAndLidarFrameTruth) {
  KittiRoot root;
  testing::StageHarness src(source_yaml(root.dir.path()));
  ASSERT_TRUE(src.run());
  auto cloud = src.output<PointCloud>("cloud");
  ASSERT_EQ(cloud->points.size(), 5u);
  EXPECT_EQ(cloud->header.sequence, 3u);
  EXPECT_EQ(cloud->header.sensor, "hdl64e");
  EXPECT_FLOAT_EQ(cloud->points[0].intensity, 127.5f);
  EXPECT_FLOAT_EQ(cloud->points[4].intensity, 255.0f);
  EXPECT_FALSE(cloud->has_ring);  // five points are not 64 laser revolutions
  auto truth = src.output<GroundTruth>("truth");
  ASSERT_TRUE(truth);
  ASSERT_EQ(truth->objects.size(), 2u);
  const ObjectTruth& p = truth->objects[0];
  EXPECT_EQ(p.cls, "pedestrian");
  EXPECT_EQ(p.id, 1);
  EXPECT_EQ(p.point_count, 4u);
  EXPECT_EQ(p.visibility, 0);
  EXPECT_NEAR(0.5 * (p.box.min[0] + p.box.max[0]), 10.3, 0.05);  // the camera is 0.3 m behind
  EXPECT_NEAR(p.box.max[2] - p.box.min[2], 1.8, 1e-5);
  const ObjectTruth& car = truth->objects[1];
  EXPECT_EQ(car.cls, "car");
  EXPECT_EQ(car.point_count, 0u);
  EXPECT_EQ(car.visibility, 2);
  EXPECT_EQ(truth->point_instance, (std::vector<std::int32_t>{1, 1, 1, 1, 0}));

  ASSERT_TRUE(src.run());
  EXPECT_EQ(src.output<PointCloud>("cloud")->header.sequence, 4u);
  EXPECT_FALSE(src.output<GroundTruth>("truth"));
  EXPECT_FALSE(src.run());
}

TEST(KittiStages, FramesAndClassesSelect) {
  KittiRoot root;
  testing::StageHarness src(source_yaml(root.dir.path(), ", frames: [000003], classes: [car]"));
  ASSERT_TRUE(src.run());
  ASSERT_EQ(src.output<GroundTruth>("truth")->objects.size(), 1u);
  EXPECT_EQ(src.output<GroundTruth>("truth")->objects[0].cls, "car");
  EXPECT_FALSE(src.run());
}

TEST(KittiStages, BadParametersAreConfigurationErrors) {
  KittiRoot root;
  EXPECT_THAT(testing::StageHarness::validate(source_yaml(root.dir.path(), ", frames: [3, x7]")).str(),
              HasSubstr("'x7' is not a frame id"));
  EXPECT_THAT(testing::StageHarness::validate(source_yaml(root.dir.path(), ", classes: [pedestrain]")).str(),
              HasSubstr("pedestrain"));
  EXPECT_THROW(testing::StageHarness(source_yaml(root.dir.path(), ", frames: [7]")), std::exception);
  EXPECT_THROW(testing::StageHarness(source_yaml(root.dir / "nowhere")), std::exception);
}

TEST(KittiStages, CorruptInputsNameTheirFiles) {
  {
    KittiRoot root;
    root.dir.write("velodyne/000003.bin", std::string(17, 'x'));
    testing::StageHarness src(source_yaml(root.dir.path()));
    EXPECT_THAT(error_of_run(src), HasSubstr("000003.bin: 17 bytes is not a whole number of 16-byte points"));
  }
  {
    KittiRoot root;
    root.dir.write("label_2/000003.txt", "Pedestrian 0.00 0 0.00 500 150 560 300 1.80 0.60\n");
    testing::StageHarness src(source_yaml(root.dir.path()));
    EXPECT_THAT(error_of_run(src), HasSubstr("label_2/000003.txt:1: expected 15 columns"));
  }
  {
    KittiRoot root;
    fs::remove(root.dir / "calib/000003.txt");
    testing::StageHarness src(source_yaml(root.dir.path()));
    EXPECT_THAT(error_of_run(src), HasSubstr("calib/000003.txt: no calibration file"));
  }
}

// The six real frames through the stage: the axis-aligned boxes must be centred on the
// derived LiDAR-frame boxes and hold their point counts.
TEST(KittiStages, RealFramesMatchDerivedLabels) {
  const fs::path data = fs::path(PNLIDAR_SHARED_DATA_DIR) / "kitti_object";
  if (!fs::is_directory(data / "training")) GTEST_SKIP() << "shared KITTI data not found at " << data;
  testing::StageHarness src(source_yaml(data / "training"));
  int frames = 0, objects = 0;
  while (src.run()) {
    auto cloud = src.output<PointCloud>("cloud");
    auto truth = src.output<GroundTruth>("truth");
    ASSERT_TRUE(cloud && truth);
    EXPECT_TRUE(cloud->has_ring) << "frame " << cloud->header.sequence;
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.txt", (unsigned long long)cloud->header.sequence);
    std::ifstream in(data / "derived_label_lidar" / name);
    std::size_t k = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream w(line);
      std::string type;
      double t, o, x, y, z, l, wd, h, yaw;
      std::uint32_t n;
      w >> type >> t >> o >> x >> y >> z >> l >> wd >> h >> yaw >> n;
      ASSERT_LT(k, truth->objects.size());
      const ObjectTruth& ot = truth->objects[k++];
      EXPECT_NEAR(0.5 * (ot.box.min[0] + ot.box.max[0]), x, 0.002) << type;
      EXPECT_NEAR(0.5 * (ot.box.min[1] + ot.box.max[1]), y, 0.002) << type;
      EXPECT_NEAR(0.5 * (ot.box.min[2] + ot.box.max[2]), z, 0.002) << type;
      EXPECT_EQ(ot.point_count, n) << type;
      ++objects;
    }
    EXPECT_EQ(k, truth->objects.size());
    ++frames;
  }
  EXPECT_EQ(frames, 6);
  EXPECT_EQ(objects, 10);
}

GroundTruth sample_truth() {
  GroundTruth t;
  t.header.sequence = 12;
  ObjectTruth o;
  o.cls = "pedestrian";
  o.box.min = {9.7f, -0.3f, -1.7f};
  o.box.max = {10.3f, 0.3f, 0.1f};
  o.visibility = 1;
  o.point_count = 42;
  t.objects.push_back(o);
  return t;
}

TEST(KittiStages, LabelSinkWithoutCalibWritesTheLidarVariant) {
  ScratchDir out;
  testing::StageHarness sink("type: sinks.kitti_labels", {}, out.path());
  sink.push("truth", std::make_shared<GroundTruth>(sample_truth()));
  sink.run();
  const std::string text = kitti::testing::read_text(out / "label_2/000012.txt");
  EXPECT_THAT(text, ::testing::StartsWith("# type truncated occluded x y z l w h yaw num_points_in_box"));
  EXPECT_THAT(text, HasSubstr("\nPedestrian 0.00 1 10.000 0.000 -0.800 0.60 0.60 1.80 0.0000 42\n"));
}

TEST(KittiStages, LabelSinkWithCalibWritesCameraLabelsThatReadBack) {
  ScratchDir out;
  const fs::path calib = out.write("calib.txt", kitti::testing::calib_text());
  testing::StageHarness sink("type: sinks.kitti_labels\nparams: {calib: '" + calib.string() + "'}", {}, out.path());
  sink.push("truth", std::make_shared<GroundTruth>(sample_truth()));
  sink.run();
  const auto labels = kitti::read_kitti_labels(out / "label_2/000012.txt");
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].type, "Pedestrian");
  EXPECT_EQ(labels[0].occluded, 1);
  EXPECT_GT(labels[0].bbox[2], labels[0].bbox[0]);
  const kitti::LidarBox back = kitti::camera_to_lidar(labels[0], kitti::read_kitti_calib(calib));
  // Two decimals in the file: centimetres.
  EXPECT_NEAR(back.centre[0], 10.0, 0.01);
  EXPECT_NEAR(back.centre[1], 0.0, 0.01);
  EXPECT_NEAR(back.centre[2], -0.8, 0.01);
  EXPECT_NEAR(kitti::wrap_angle(back.yaw), 0.0, 0.006);
  EXPECT_NEAR(back.height, 1.8, 0.005);
}

// Two clusters a classifier scored (0.9: a person; 0.2: not), and one it could not score yet.
std::shared_ptr<Detections> sample_detections() {
  auto cloud = std::make_shared<PointCloud>();
  for (float z : {-1.7f, 0.1f}) cloud->points.push_back({9.7f, -0.3f, z, 1, 0, 0, 0}), cloud->points.push_back({10.3f, 0.3f, z, 1, 0, 0, 0});
  for (float z : {-1.0f, 0.0f}) cloud->points.push_back({5, 5, z, 1, 0, 0, 0});
  cloud->points.push_back({20, 0, 0, 1, 0, 0, 0});
  auto clusters = std::make_shared<ClusterList>();
  clusters->cloud = cloud;
  clusters->add(std::vector<std::uint32_t>{0, 1, 2, 3});
  clusters->add(std::vector<std::uint32_t>{4, 5});
  clusters->add(std::vector<std::uint32_t>{6});
  auto d = std::make_shared<Detections>();
  d->header.sequence = 12;
  d->clusters = clusters;
  d->probability = {0.9f, 0.2f, std::numeric_limits<float>::quiet_NaN()};
  d->human = {1, 0, 0};
  return d;
}

TEST(KittiStages, LabelSinkWritesDetectionsWithTheirScores) {
  ScratchDir out;
  {
    testing::StageHarness sink("type: sinks.kitti_labels\nparams: {dir: results}", {}, out.path());
    sink.push("detections", sample_detections());
    sink.run();
  }
  const std::string text = kitti::testing::read_text(out / "results/000012.txt");
  EXPECT_THAT(text, HasSubstr("\nPedestrian 0.00 0 10.000 0.000 -0.800 0.60 0.60 1.80 0.0000 4 0.9000\n"));
  EXPECT_THAT(text, HasSubstr(" 2 0.2000\n"));  // below the threshold too: the evaluation sweeps the score
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);  // the header and two lines; no score, no line
  // In the camera frame, the score is the 16th column, which the reader takes back.
  const fs::path calib = out.write("calib.txt", kitti::testing::calib_text());
  {
    testing::StageHarness sink("type: sinks.kitti_labels\nparams: {dir: cam, min_score: 0.5, calib: '" + calib.string() + "'}", {},
                               out.path());
    sink.push("detections", sample_detections());
    sink.run();
  }
  const auto labels = kitti::read_kitti_labels(out / "cam/000012.txt");
  ASSERT_EQ(labels.size(), 1u);
  ASSERT_TRUE(labels[0].score.has_value());
  EXPECT_FLOAT_EQ(*labels[0].score, 0.9f);
}

TEST(KittiStages, LabelSinkRefusesTruthAndDetectionsInOneInstance) {
  ScratchDir out;
  testing::StageHarness sink("type: sinks.kitti_labels", {}, out.path());
  sink.push("truth", std::make_shared<GroundTruth>(sample_truth()));
  sink.push("detections", sample_detections());
  EXPECT_THROW(sink.run(), RuntimeError);
}

TEST(KittiStages, LabelSinkRejectsABadCalibAtOpen) {
  ScratchDir out;
  const fs::path calib = out.write("calib.txt", "R0_rect: 1 0 0 0 1 0 0 0 1\n");
  EXPECT_THROW(testing::StageHarness("type: sinks.kitti_labels\nparams: {calib: '" + calib.string() + "'}", {}, out.path()),
               std::exception);
}

}  // namespace
}  // namespace pnlidar
