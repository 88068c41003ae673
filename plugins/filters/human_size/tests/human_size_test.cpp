#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "human_size.h"

namespace pnlidar::seg {
namespace {

using Box = std::array<float, 3>;

float below(float v) { return std::nextafter(v, -1e9f); }
float above(float v) { return std::nextafter(v, 1e9f); }

TEST(HumanSizeFilter, TheLimitsOfEquationThreeAreInclusive) {
  const HumanSizeFilter f;  // w, d in [0.2, 1], h in [0.2, 2], min z <= 2
  EXPECT_TRUE(f.keeps(Box{0, 0, 0}, Box{0.2f, 0.2f, 0.2f}));  // exactly the minima
  EXPECT_TRUE(f.keeps(Box{0, 0, 0}, Box{1.0f, 1.0f, 2.0f}));  // exactly the maxima
  EXPECT_TRUE(f.keeps(Box{0, 0, 0}, Box{0.5f, 0.4f, 1.7f}));  // a person
}

TEST(HumanSizeFilter, EachExtentJustOutsideIsRejected) {
  const HumanSizeFilter f;
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{below(0.2f), 0.5f, 1.0f}));  // width
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{above(1.0f), 0.5f, 1.0f}));
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{0.5f, below(0.2f), 1.0f}));  // depth
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{0.5f, above(1.0f), 1.0f}));
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{0.5f, 0.5f, below(0.2f)}));  // height
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{0.5f, 0.5f, above(2.0f)}));
}

TEST(HumanSizeFilter, WidthIsTheExtentAlongXAndDepthAlongY) {
  const HumanSizeFilter f(HumanSizeLimits{.width = {0.0, 0.3}, .depth = {0.5, 1.0}});
  EXPECT_TRUE(f.keeps(Box{10, -0.4f, -0.8f}, Box{10.25f, 0.4f, 0.9f}));   // 0.25 along x, 0.8 along y
  EXPECT_FALSE(f.keeps(Box{10, -0.1f, -0.8f}, Box{10.8f, 0.15f, 0.9f}));  // the same turned by 90 deg
}

TEST(HumanSizeFilter, TheLowestPointMustBeAtMostMaxMinZ) {
  const HumanSizeFilter f;
  EXPECT_TRUE(f.keeps(Box{0, 0, 2.0f}, Box{0.5f, 0.5f, 2.5f}));         // min z exactly 2.0
  EXPECT_FALSE(f.keeps(Box{0, 0, above(2.0f)}, Box{0.5f, 0.5f, 2.5f}));
  const HumanSizeFilter low(HumanSizeLimits{.max_min_z = -0.5});
  EXPECT_TRUE(low.keeps(Box{0, 0, -0.8f}, Box{0.5f, 0.5f, 0.9f}));
  EXPECT_FALSE(low.keeps(Box{0, 0, -0.4f}, Box{0.5f, 0.5f, 0.9f}));
}

TEST(HumanSizeFilter, ExtentsAreSinglePrecisionDifferences) {
  // 5.2f - 5.0f is 0.19999981f in float: just under 0.2, so rejected, as in the authors' code.
  const HumanSizeFilter f;
  EXPECT_LT(5.2f - 5.0f, 0.2f);
  EXPECT_FALSE(f.keeps(Box{5.0f, 0, 0}, Box{5.2f, 0.5f, 1.0f}));
  EXPECT_TRUE(f.keeps(Box{5.0f, 0, 0}, Box{5.25f, 0.5f, 1.0f}));
}

TEST(HumanSizeFilter, AnEmptyOrBrokenBoxIsRejected) {
  const HumanSizeFilter f;
  // What ClusterList::add gives a cluster with no points.
  EXPECT_FALSE(f.keeps(Box{1e30f, 1e30f, 1e30f}, Box{-1e30f, -1e30f, -1e30f}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(f.keeps(Box{0, 0, 0}, Box{nan, 0.5f, 1.0f}));
  EXPECT_FALSE(f.keeps(Box{0, 0, nan}, Box{0.5f, 0.5f, 1.0f}));
}

}  // namespace
}  // namespace pnlidar::seg
