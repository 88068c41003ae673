// Issue 12's promise on real scans: on the KITTI frames, no person that a clusterer segments
// correctly becomes wrong after clustering.refine. Each labelled person (two pedestrians and
// a cyclist) is alone in its frame, so running pipelines/segmentation/kitti.yaml one frame at
// a time scores each person by itself, for each clusterer with and without the refinement.

#include <fstream>

#include <nlohmann/json.hpp>

#include "framework/test_support.h"

namespace pnlidar::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = PNLIDAR_SOURCE_DIR;
const fs::path kKitti = kSource / ".." / "shared" / "data" / "kitti_object" / "training";

nlohmann::json metrics_of_frame(const std::string& frame, const fs::path& out) {
  const CommandResult r = run_command("KITTI_ROOT=" + kKitti.string() + " " + std::string(PNLIDAR_CLI) + " run " +
                                      (kSource / "pipelines/segmentation/kitti.yaml").string() +
                                      " --set source.frames=[" + frame + "] -q -o " + out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  std::ifstream in(out / "metrics.json");
  return nlohmann::json::parse(in, nullptr, false);
}

TEST(KittiRefine, NoPersonCorrectBeforeTheRefinementIsWrongAfterIt) {
  if (!fs::exists(kKitti)) GTEST_SKIP() << "KITTI frames not found at " << kKitti << " (../shared/data is optional)";
  TempDir tmp;
  int people = 0, correct_before = 0;
  for (const std::string frame : {"000000", "000001", "000005"}) {
    const nlohmann::json m = metrics_of_frame(frame, tmp / frame);
    ASSERT_TRUE(m.is_object()) << "frame " << frame;
    for (const std::string clusterer : {"adaptive", "euclidean", "run", "depth"}) {
      const nlohmann::json& before = m.at("seg_" + clusterer);
      const nlohmann::json& after = m.at("seg_" + clusterer + "_refined");
      ASSERT_EQ(before.at("humans"), 1) << "frame " << frame << " holds one person";
      ASSERT_EQ(after.at("humans"), 1);
      const int was = before.at("correct").get<int>(), is = after.at("correct").get<int>();
      EXPECT_GE(is, was) << "frame " << frame << ", " << clusterer << ": correct alone, wrong refined";
      people += 1;
      correct_before += was;
    }
  }
  EXPECT_EQ(people, 12);
  // docs/segmentation.md: adaptive, Euclidean and depth get all three; run misses the cyclist.
  EXPECT_EQ(correct_before, 11);
}

}  // namespace
}  // namespace pnlidar::test
