// Boxes between the camera and LiDAR frames, the points inside them, and frame truth.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/kitti_boxes.h"
#include "core/kitti_truth.h"
#include "kitti_test_data.h"

namespace pnlidar::kitti {
namespace {

constexpr double kPi = std::numbers::pi;

KittiCalib exact_axes() { return parse_kitti_calib(testing::calib_text(0.0, true, 0.0), "c.txt"); }

KittiObject camera_object(float x, float y, float z, float ry) {
  KittiObject o;
  o.type = "Pedestrian";
  o.h = 1.8f, o.w = 0.6f, o.l = 1.0f;
  o.x = x, o.y = y, o.z = z;
  o.ry = ry;
  return o;
}

TEST(KittiBoxes, BottomCentreLiftedByHalfTheHeightInTheLidarFrame) {
  const KittiCalib c = exact_axes();
  const KittiObject o = camera_object(1.5f, 1.6f, 10.0f, 0.0f);
  const LidarBox b = camera_to_lidar(o, c);
  const Eigen::Vector3d bottom = c.to_velo(Eigen::Vector3d(1.5, 1.6, 10.0));
  EXPECT_NEAR(b.centre[0], bottom.x(), 1e-9);
  EXPECT_NEAR(b.centre[1], bottom.y(), 1e-9);
  EXPECT_NEAR(b.centre[2], bottom.z() + 0.9, 1e-6);
  // Roughly 10 m ahead of the camera (which is 0.3 m behind the LiDAR), 1.5 m to the right.
  EXPECT_NEAR(b.centre[0], 10.3, 0.1);
  EXPECT_NEAR(b.centre[1], -1.5, 0.1);
  EXPECT_EQ(b.length, o.l);
  EXPECT_EQ(b.width, o.w);
  EXPECT_EQ(b.height, o.h);
}

TEST(KittiBoxes, YawIsMinusRyMinusHalfPiUpToTheCalibrationsOwnYaw) {
  for (double calib_yaw : {0.0, 0.01}) {
    const KittiCalib c = parse_kitti_calib(testing::calib_text(calib_yaw, true, 0.0), "c.txt");
    for (float ry : {0.0f, 0.01f, 1.57f, -2.5f, 3.1f}) {
      const LidarBox b = camera_to_lidar(camera_object(0, 1.6f, 10, ry), c);
      // The 6 mrad tilt of R0_rect about the camera x axis changes headings far less.
      EXPECT_NEAR(wrap_angle(b.yaw - (-double(ry) - kPi / 2 - calib_yaw)), 0.0, 1e-4) << ry << " " << calib_yaw;
    }
  }
  // A rectifying rotation about the camera's vertical axis turns headings by as much: the
  // -ry - pi/2 shortcut misses it, taking the direction through the calibration does not.
  const KittiCalib turned = parse_kitti_calib(testing::calib_text(0.0, true, 0.004), "c.txt");
  const LidarBox b = camera_to_lidar(camera_object(0, 1.6f, 10, 0.5f), turned);
  EXPECT_NEAR(std::fabs(wrap_angle(b.yaw - (-0.5 - kPi / 2))), 0.004, 1e-4);
}

TEST(KittiBoxes, CameraAndLidarConversionsAreInverse) {
  const KittiCalib c = parse_kitti_calib(testing::calib_text(0.01), "c.txt");
  const KittiObject o = camera_object(-4.2f, 1.7f, 23.0f, 1.2f);
  const LidarBox b = camera_to_lidar(o, c);
  KittiObject back;
  lidar_to_camera(b, c, back);
  EXPECT_NEAR(back.x, o.x, 1e-5);
  EXPECT_NEAR(back.y, o.y, 1e-5);
  EXPECT_NEAR(back.z, o.z, 1e-5);
  // A heading is kept as a yaw in the LiDAR frame, so the camera tilt (mrad) costs a
  // second-order error (tens of microradians) on the way back.
  EXPECT_NEAR(back.ry, o.ry, 1e-4);
  EXPECT_EQ(back.h, o.h);
  // alpha = ry - atan2(x, z), the KITTI observation angle.
  EXPECT_NEAR(back.alpha, wrap_angle(o.ry - std::atan2(o.x, o.z)), 1e-4);
  // A box in front of the camera projects into the image; left < right, top < bottom.
  EXPECT_GT(back.bbox[2], back.bbox[0]);
  EXPECT_GT(back.bbox[3], back.bbox[1]);
  EXPECT_NEAR(0.5 * (back.bbox[0] + back.bbox[2]), 600 + 700 * (o.x / o.z), 15.0);
}

TEST(KittiBoxes, BehindTheCameraThereIsNoImageBox) {
  const KittiCalib c = exact_axes();
  LidarBox b;
  b.centre = {-10, 0, 0};
  b.length = b.width = b.height = 1;
  KittiObject o;
  lidar_to_camera(b, c, o);
  EXPECT_EQ(o.bbox[0], -1.0f);
  EXPECT_EQ(o.bbox[3], -1.0f);
}

TEST(KittiBoxes, PointsInsideTheOrientedBox) {
  LidarBox b;
  b.centre = {10, 5, -0.5};
  b.length = 4, b.width = 2, b.height = 1.5;
  b.yaw = kPi / 4;
  const float along = 1.9f, across = 0.9f;
  const float c = float(std::cos(kPi / 4)), s = float(std::sin(kPi / 4));
  EXPECT_TRUE(inside(b, 10 + c * along - s * across, 5 + s * along + c * across, -0.5f));
  EXPECT_FALSE(inside(b, 10 + c * 2.1f, 5 + s * 2.1f, -0.5f));  // beyond the length face
  EXPECT_FALSE(inside(b, 10 + 1.9f, 5, -0.5f));                  // inside the axis-aligned box only
  EXPECT_TRUE(inside(b, 10, 5, -0.5f + 0.75f));                  // the height faces are inclusive
  EXPECT_FALSE(inside(b, 10, 5, -0.5f + 0.76f));
}

TEST(KittiBoxes, AxisAlignedBoundsAroundTheRotatedBox) {
  LidarBox b;
  b.centre = {1, 2, 3};
  b.length = 4, b.width = 2, b.height = 1;
  std::array<float, 3> lo, hi;
  b.yaw = kPi / 2;
  axis_aligned_bounds(b, lo, hi);
  EXPECT_NEAR(hi[0] - lo[0], 2.0, 1e-6);
  EXPECT_NEAR(hi[1] - lo[1], 4.0, 1e-6);
  EXPECT_NEAR(lo[2], 2.5, 1e-6);
  b.yaw = kPi / 4;
  axis_aligned_bounds(b, lo, hi);
  EXPECT_NEAR(hi[0] - lo[0], 6.0 / std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(0.5 * (hi[1] + lo[1]), 2.0, 1e-6);
}

TEST(KittiTruth, CountsPointsLabelsThemAndRatesVisibility) {
  const KittiCalib c = exact_axes();
  std::vector<KittiObject> labels = {camera_object(0, 1.6f, 10, -kPi / 2), camera_object(0, 1.6f, 20, 0)};
  labels[1].type = "Car";
  labels[1].occluded = 1;
  KittiObject dontcare = labels[0];
  dontcare.type = "DontCare";
  labels.push_back(dontcare);
  const LidarBox first = camera_to_lidar(labels[0], c);
  std::vector<VeloPoint> points;
  for (int i = 0; i < 5; ++i)
    points.push_back({float(first.centre[0]) + 0.05f * float(i), float(first.centre[1]), float(first.centre[2]), 0});
  points.push_back({50, 50, 0, 0});

  LidarTruth t = lidar_truth(labels, c, points, {});
  ASSERT_EQ(t.objects.size(), 2u);  // DontCare skipped
  EXPECT_EQ(t.objects[0].cls, "pedestrian");
  EXPECT_EQ(t.objects[0].point_count, 5u);
  EXPECT_EQ(t.objects[0].visibility, 0);
  EXPECT_NEAR(t.objects[0].centroid[0], first.centre[0] + 0.1, 1e-5);
  EXPECT_EQ(t.objects[1].point_count, 0u);
  EXPECT_EQ(t.objects[1].visibility, 2);  // no point: not seen
  EXPECT_EQ(t.point_instance, (std::vector<std::int32_t>{1, 1, 1, 1, 1, 0}));
  EXPECT_EQ(t.point_class[0], class_code("pedestrian"));
  EXPECT_EQ(t.point_class[5], 0);

  EXPECT_EQ(lidar_truth(labels, c, points, {"car"}).objects.size(), 1u);
  labels[0].truncated = 0.3f;
  EXPECT_EQ(visibility_of(labels[0], 5), 1);
  labels[0].truncated = 0.0f;
  labels[0].occluded = 3;
  EXPECT_EQ(visibility_of(labels[0], 5), 1);
}

}  // namespace
}  // namespace pnlidar::kitti
