// `pnlidar simulate` and `pnlidar convert` with the built-in plugins, run as a user would.

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "framework/test_support.h"

namespace pnlidar::test {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

Result cli(const std::string& args) { return run_command(std::string(PNLIDAR_CLI) + " " + args); }

// Point counts per frame from index.csv.
std::vector<long> counts(const fs::path& dir) {
  std::ifstream in(dir / "index.csv");
  std::string line;
  std::getline(in, line);  // header
  std::vector<long> out;
  while (std::getline(in, line)) out.push_back(std::stol(line.substr(line.rfind(',') + 1)));
  return out;
}

// The POINTS line of a PCD header.
long pcd_points(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("POINTS ", 0) == 0) return std::stol(line.substr(7));
  return -1;
}

const fs::path kShared = fs::path(PNLIDAR_SOURCE_DIR) / ".." / "shared" / "data";

TEST(SimulateCommand, WritesPcdFilesLabelsAndAnIndex) {
  TempDir tmp;
  Result r = cli("simulate tiny --frames 3 --seed 5 -q -o " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  auto n = counts(tmp.path());
  ASSERT_EQ(n.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    fs::path pcd = tmp / ("00000" + std::to_string(i) + ".pcd");
    EXPECT_EQ(pcd_points(pcd), n[std::size_t(i)]) << pcd;
    EXPECT_TRUE(fs::exists(tmp / "label" / ("00000" + std::to_string(i) + ".txt")));
  }
  std::ifstream label(tmp / "label" / "000000.txt");
  std::string first;
  label >> first;
  EXPECT_EQ(first, "pedestrian");
}

TEST(SimulateCommand, NamesTheShippedScenariosWhenOneIsUnknown) {
  Result r = cli("simulate tiyn -o /tmp/unused");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("did you mean 'tiny'?"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("two_people_crossing"), std::string::npos) << r.out;
}

TEST(ConvertCommand, ReadsBackWhatSimulateWrote) {
  TempDir tmp;
  ASSERT_EQ(cli("simulate tiny --frames 4 -q -o " + (tmp / "sim").string()).code, 0);
  Result r = cli("convert " + (tmp / "sim").string() + " -q -o " + (tmp / "again").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(counts(tmp / "sim"), counts(tmp / "again"));
}

TEST(ConvertCommand, ConvertsKittiFramesWithTheirPedestrians) {
  fs::path kitti = kShared / "kitti_object" / "training";
  if (!fs::exists(kitti)) GTEST_SKIP() << "KITTI frames not found at " << kitti << " (../shared/data is optional)";
  TempDir tmp;
  Result r = cli("convert " + kitti.string() + " -q -o " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(counts(tmp.path()).size(), 6u);
  std::ifstream label(tmp / "label" / "000000.txt");
  std::stringstream ss;
  ss << label.rdbuf();
  EXPECT_NE(ss.str().find("pedestrian"), std::string::npos) << ss.str();
}

TEST(ConvertCommand, GivesTheVlp16FramesAndPointCountsVeloViewExpects) {
  fs::path pcap = kShared / "vlp16_pcap" / "vlp-16-test-90deg-1-50-frames.pcap";
  if (!fs::exists(pcap)) GTEST_SKIP() << "VLP-16 capture not found at " << pcap << " (../shared/data is optional)";
  if (cli("describe sources.pcap").code != 0)
    GTEST_SKIP() << "sources.pcap is not built here (libpcap missing, or io/velodyne in PNLIDAR_DISABLE_PLUGINS)";
  TempDir tmp;
  Result r = cli("convert " + pcap.string() + " -q -o " + tmp.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  auto n = counts(tmp.path());
  // Kitware's vlp-16.test: 52 frames; frame 0 = 5736, 2 = 13898, 16 = 13860, 51 = 274 points.
  ASSERT_EQ(n.size(), 52u);
  EXPECT_EQ(n[0], 5736);
  EXPECT_EQ(n[2], 13898);
  EXPECT_EQ(n[16], 13860);
  EXPECT_EQ(n[51], 274);
}

TEST(ConvertCommand, RefusesAnInputItCannotRecognise) {
  TempDir tmp;
  { std::ofstream(tmp / "notes.txt") << "hello\n"; }
  Result r = cli("convert " + (tmp / "notes.txt").string() + " -o " + (tmp / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cannot tell the format"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pnlidar::test
