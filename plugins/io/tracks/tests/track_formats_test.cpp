#include <gtest/gtest.h>

#include <cmath>

#include "core/track_formats.h"

namespace pnlidar::track_formats {
namespace {

TEST(TrackFormats, MotLinesAreOneBasedGroundBoxesInMetres) {
  const TrackRow r{41, 7, 2.5, -1.25, 0, 0, 0.875f};
  EXPECT_EQ(mot_line(r, PersonSize{}), "42,7,2.200,-1.550,0.600,0.600,0.8750,2.500,-1.250,0");
}

TEST(TrackFormats, KittiLinesAreZeroBasedWithTheBoxAndHeading) {
  const TrackRow r{41, 7, 10, 2, -0.9, M_PI / 2, 1.0f};
  EXPECT_EQ(kitti_line(r, PersonSize{}, "Pedestrian"),
            "41 7 Pedestrian 0 0 -10 -1 -1 -1 -1 1.70 0.60 0.60 10.000 2.000 -0.900 1.5708 1.0000");
}

}  // namespace
}  // namespace pnlidar::track_formats
