#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "z_pass_through.h"

namespace pnlidar::seg {
namespace {

struct P {
  float x, y, z;
};

TEST(ZPassThrough, KeepsBothLimitsInclusiveAsFloatsLikePcl) {
  ZPassThrough band(-0.8, 1.2);
  EXPECT_TRUE(band.keeps(P{1, 0, -0.8f}));   // exactly z_min
  EXPECT_TRUE(band.keeps(P{1, 0, 1.2f}));    // exactly z_max
  EXPECT_FALSE(band.keeps(P{1, 0, std::nextafter(-0.8f, -1.0f)}));
  EXPECT_FALSE(band.keeps(P{1, 0, std::nextafter(1.2f, 2.0f)}));
  EXPECT_TRUE(band.keeps(P{1, 0, 0.0f}));
  EXPECT_FALSE(band.keeps(P{1, 0, -3.0f}));
}

TEST(ZPassThrough, DropsPointsWithANonFiniteCoordinate) {
  ZPassThrough band(-1e9, 1e9);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(band.keeps(P{nan, 0, 0}));
  EXPECT_FALSE(band.keeps(P{0, inf, 0}));
  EXPECT_FALSE(band.keeps(P{0, 0, nan}));
  EXPECT_TRUE(band.keeps(P{0, 0, 0}));
}

TEST(ZPassThrough, AnEmptyBandKeepsOnlyOneHeight) {
  ZPassThrough band(0.5, 0.5);
  EXPECT_TRUE(band.keeps(P{0, 0, 0.5f}));
  EXPECT_FALSE(band.keeps(P{0, 0, 0.51f}));
}

}  // namespace
}  // namespace pnlidar::seg
