#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/label_points.h"
#include "core/lcas_labels.h"

namespace pnlidar::pcd {
namespace {

using ::testing::HasSubstr;

// The example line of the reference notes (cloud_annotation_tool output).
const std::string kExample =
    "pedestrian 16.8915 0.282575 0.0424143 16.7578 0.0922886 -0.296726 17.0572 0.498739 0.297738 0";

std::string error_of(const std::string& text) {
  try {
    parse_lcas_labels(text, "label/1464001237.670017000.txt");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LcasLabels, ParsesTheToolsFormat) {
  auto labels = parse_lcas_labels(kExample + "\ngroup 1 2 3 0 1 2 2 3 4 1\n", "f.txt");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].cls, "pedestrian");
  EXPECT_FLOAT_EQ(labels[0].centroid[0], 16.8915f);
  EXPECT_FLOAT_EQ(labels[0].min[2], -0.296726f);
  EXPECT_FLOAT_EQ(labels[0].max[1], 0.498739f);
  EXPECT_EQ(labels[0].visibility, 0);
  EXPECT_EQ(labels[1].cls, "group");
  EXPECT_EQ(labels[1].visibility, 1);
}

TEST(LcasLabels, FormatsExactlyAsTheToolDid) {
  auto labels = parse_lcas_labels(kExample, "f.txt");
  EXPECT_EQ(format_lcas_label(labels[0]), kExample);
  LcasLabel l{"pedestrian", {1.0f / 3.0f, -2.5f, 1e-7f}, {0, -1234567.0f, 0.000123456f}, {10, 20, 30}, 1};
  EXPECT_EQ(format_lcas_label(l), "pedestrian 0.333333 -2.5 1e-07 0 -1.23457e+06 0.000123456 10 20 30 1");
}

TEST(LcasLabels, SkipsBlankCommentAndDontcareLines) {
  auto labels = parse_lcas_labels("\n# note\n" + kExample + "\ndontcare 1 2 3 0 1 2 2 3 4 0\n\n", "f.txt");
  EXPECT_EQ(labels.size(), 1u);
}

TEST(LcasLabels, ALineWithTenColumnsNamesFileAndLine) {
  EXPECT_THAT(error_of(kExample + "\npedestrian 1 2 3 0 1 2 2 3 4\n"),
              HasSubstr("label/1464001237.670017000.txt:2: expected 11 columns (class cx cy cz minx miny minz "
                        "maxx maxy maxz visibility), found 10"));
}

TEST(LcasLabels, RejectsBadNumbersBoxesAndVisibility) {
  EXPECT_THAT(error_of("pedestrian 1 2 x3 0 1 2 2 3 4 0"), HasSubstr(":1: cz is not a finite number: 'x3'"));
  EXPECT_THAT(error_of("pedestrian 1 2 nan 0 1 2 2 3 4 0"), HasSubstr(":1: cz is not a finite number: 'nan'"));
  EXPECT_THAT(error_of("pedestrian 1 2 3 0 5 2 2 3 4 0"), HasSubstr(":1: box miny 5 is above maxy 3"));
  EXPECT_THAT(error_of("pedestrian 1 2 3 0 1 2 2 3 4 2"), HasSubstr(":1: visibility must be 0 (visible) or 1"));
}

Scan scan_of(std::initializer_list<std::array<float, 3>> xyz, std::vector<std::int32_t> ids = {}) {
  Scan s;
  for (const auto& p : xyz) s.points.push_back({p[0], p[1], p[2], 0, 0, 0});
  s.instance = std::move(ids);
  s.label.assign(s.instance.size(), 0);
  return s;
}

TEST(LabelPoints, CountsPointsInsideBoxesDespiteSixDigitRounding) {
  // A box written with 6 digits: the extreme point 16.75784 was rounded to 16.7578.
  LcasLabel l = parse_lcas_labels(kExample, "f.txt")[0];
  Scan s = scan_of({{16.75784f, 0.2f, 0.0f}, {16.9f, 0.3f, 0.1f}, {17.2f, 0.3f, 0.1f}, {16.9f, 0.3f, 0.5f}});
  auto m = match_labels_to_points(s, {l});
  EXPECT_EQ(m[0].point_count, 2u);
  EXPECT_EQ(m[0].instance, 0);
}

TEST(LabelPoints, RecoversInstanceIdsFromPerPointTruth) {
  // Two people side by side, boxes overlapping: each box takes the id most of its points have.
  LcasLabel a{"pedestrian", {0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 0};
  LcasLabel b{"pedestrian", {0, 0, 0}, {0.8f, 0, 0}, {2, 1, 1}, 0};
  Scan s = scan_of({{0.1f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.9f, 0.5f, 0.5f},                      // id 4
                    {0.85f, 0.5f, 0.5f}, {1.2f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}, {1.9f, 0.5f, 0.5f},  // id 9
                    {5.0f, 5.0f, 0.0f}},                                                              // scene
                   {4, 4, 4, 9, 9, 9, 9, 0});
  auto m = match_labels_to_points(s, {b, a});
  EXPECT_EQ(m[0].instance, 9);
  EXPECT_EQ(m[0].point_count, 4u);
  EXPECT_EQ(m[1].instance, 4);
  EXPECT_EQ(m[1].point_count, 3u);
}

}  // namespace
}  // namespace pnlidar::pcd
