#include <gtest/gtest.h>

#include <cmath>

#include "core/pose_errors.h"

namespace pnlidar::eval {
namespace {

TEST(PoseErrors, SummarisesTranslationAndHeading) {
  PoseErrors e;
  // Errors of 0.1, 0.2, ..., 1.0 m along x, heading errors wrapped across +-pi.
  for (int k = 1; k <= 10; ++k) e.add(0.1 * k, 5.0, M_PI - 0.01, 0.0, 5.0, -M_PI + 0.01);
  const PoseErrorSummary s = e.summary();
  EXPECT_EQ(s.frames, 10u);
  EXPECT_NEAR(s.mean_m, 0.55, 1e-12);
  EXPECT_NEAR(s.rmse_m, std::sqrt(0.385), 1e-12);
  EXPECT_NEAR(s.median_m, 0.6, 1e-12);  // the nearest rank of the middle
  EXPECT_NEAR(s.p95_m, 1.0, 1e-12);
  EXPECT_NEAR(s.max_m, 1.0, 1e-12);
  EXPECT_NEAR(s.last_m, 1.0, 1e-12);
  EXPECT_NEAR(s.mean_yaw_rad, 0.02, 1e-9);  // not 2 pi - 0.02
  EXPECT_NEAR(s.max_yaw_rad, 0.02, 1e-9);
}

TEST(PoseErrors, NoFramesGiveZeros) {
  const PoseErrorSummary s = PoseErrors{}.summary();
  EXPECT_EQ(s.frames, 0u);
  EXPECT_EQ(s.max_m, 0.0);
}

}  // namespace
}  // namespace pnlidar::eval
