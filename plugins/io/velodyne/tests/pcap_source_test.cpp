#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "pcap_writer.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"
#include "synthetic_packets.hpp"

namespace pnlidar {
namespace {

namespace fs = std::filesystem;
using velodyne::testing::PcapWriter;
using velodyne::testing::SpinningSensor;

const fs::path kVeloViewPcap = fs::path(PNLIDAR_SHARED_DATA_DIR) / "vlp16_pcap/vlp-16-test-90deg-1-50-frames.pcap";

std::vector<std::shared_ptr<const PointCloud>> run_all(const std::string& yaml) {
  testing::StageHarness h(yaml);
  return h.run_to_end<PointCloud>("cloud");
}

std::string pcap_stage(const fs::path& file, const std::string& extra = "") {
  return "type: sources.pcap\nparams: {file: '" + file.string() + "'" + extra + "}\n";
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("pnlidar_velodyne_" + std::to_string(::getpid()) + "_" + name);
}

// VeloView's own test of this recording (Testing/vlp-16.test): 52 frames, the first and the
// last partial, and the positions of two points of frame 16 (VeloView's axes: x right,
// y forward; ours: x forward, y left).
TEST(PcapSourceRealData, MatchesVeloViewFrameAndPointCounts) {
  if (!fs::exists(kVeloViewPcap)) GTEST_SKIP() << "no VeloView test recording at " << kVeloViewPcap;
  auto clouds = run_all(pcap_stage(kVeloViewPcap));
  ASSERT_EQ(clouds.size(), 52u);
  EXPECT_EQ(clouds[0]->points.size(), 5736u);
  EXPECT_EQ(clouds[2]->points.size(), 13898u);
  EXPECT_EQ(clouds[16]->points.size(), 13860u);
  EXPECT_EQ(clouds[51]->points.size(), 274u);
  const auto& f16 = clouds[16]->points;
  auto near = [](const Point& p, double vv_x, double vv_y, double vv_z) {
    return std::hypot(p.x - vv_y, p.y + vv_x, p.z - vv_z);
  };
  // VeloView 2014 does not interpolate per laser: a few millimetres apart at 5-6 m.
  EXPECT_LT(near(f16.front(), 0.0801272, 6.04037, -1.61865), 0.02);
  EXPECT_EQ(f16.front().intensity, 4.0f);
  EXPECT_LT(near(f16.back(), -0.0094354, 4.91462, 1.31687), 0.02);
  EXPECT_EQ(f16.back().intensity, 29.0f);
  EXPECT_EQ(clouds[16]->header.sequence, 16u);
  EXPECT_EQ(clouds[16]->header.sensor, "vlp16");
  EXPECT_FALSE(clouds[16]->header.has_pose);
  EXPECT_TRUE(clouds[16]->has_time);
  // The sensor spins at 1200 rpm: 20 Hz in capture times and in point times.
  EXPECT_NEAR(clouds[17]->header.stamp - clouds[16]->header.stamp, 0.05, 0.005);
  EXPECT_NEAR(f16.back().time, 0.05, 0.005);
  for (const Point& p : f16) {
    ASSERT_LT(p.ring, 16);
    ASSERT_GE(p.time, 0.0f);
  }
}

TEST(PcapSourceRealData, WithoutPartialRotations) {
  if (!fs::exists(kVeloViewPcap)) GTEST_SKIP() << "no VeloView test recording at " << kVeloViewPcap;
  auto clouds = run_all(pcap_stage(kVeloViewPcap, ", emit_partial: false"));
  ASSERT_EQ(clouds.size(), 50u);
  EXPECT_EQ(clouds[0]->header.sequence, 1u);
  EXPECT_EQ(clouds[15]->points.size(), 13860u);
}

TEST(PcapSourceRealData, DecodesFastEnough) {
  if (!fs::exists(kVeloViewPcap)) GTEST_SKIP() << "no VeloView test recording at " << kVeloViewPcap;
  auto t0 = std::chrono::steady_clock::now();
  auto clouds = run_all(pcap_stage(kVeloViewPcap));
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // 1902 packets, 5.2 s of recording; real time with a wide margin even in a debug build.
  EXPECT_LT(s, 5.0);
  std::printf("[ measured ] 1902 packets, 52 frames in %.3f s: %.0f packets/s, %.0f frames/s\n", s, 1902 / s, 52 / s);
}

// A capture made here: two turns of a VLP-16 with position packets, foreign traffic on the
// data port, one packet with a corrupt block, and VLAN tags on half the frames.
fs::path synthetic_capture(const std::string& name, int packets = 170) {
  SpinningSensor sensor;
  sensor.start_azimuth_deg = 200;
  PcapWriter w;
  auto data = sensor.packets(packets);
  std::vector<std::uint8_t> position(512, 0), junk(100, 0x42);
  for (int i = 0; i < packets; ++i) {
    const double t = 1000.0 + i * sensor.packet_period_us() * 1e-6;
    if (i % 10 == 0) w.udp(t, 8308, position);
    if (i == 20) w.udp(t, 2368, junk);
    auto p = data[std::size_t(i)];
    if (i == 30) p[700] = 0x00;  // block 7 loses its 0xFFEE flag
    w.udp(t, 2368, p, i % 2 == 1);
  }
  fs::path file = temp_file(name);
  w.save(file);
  return file;
}

TEST(PcapSource, SyntheticCaptureSkipsForeignAndCorruptPackets) {
  fs::path file = synthetic_capture("synthetic.pcap");
  // 170 packets of 4.78 deg from 200 deg: cuts at 360 and 720, ends at 1012 deg.
  auto clouds = run_all(pcap_stage(file, ", min_range: 0.0"));
  ASSERT_EQ(clouds.size(), 3u);
  std::size_t total = 0;
  for (const auto& c : clouds) total += c->points.size();
  EXPECT_EQ(total, std::size_t(169) * 12 * 32);  // every packet but the corrupt one
  EXPECT_EQ(clouds[1]->header.sequence, 1u);
  auto whole = run_all(pcap_stage(file, ", emit_partial: false"));
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0]->points.size(), clouds[1]->points.size());
  auto far = run_all(pcap_stage(file, ", min_range: 6.0"));  // synthetic returns are at 5 m
  ASSERT_EQ(far.size(), 3u);
  EXPECT_TRUE(far[1]->points.empty());
  fs::remove(file);
}

TEST(PcapSource, CutAngleAndModelParameters) {
  fs::path file = synthetic_capture("cut.pcap");
  auto clouds = run_all(pcap_stage(file, ", cut_angle: 90, model: vlp16, sensor: front"));
  ASSERT_EQ(clouds.size(), 3u);  // cuts at 450 and 810 deg
  EXPECT_EQ(clouds[0]->header.sensor, "front");
  const Point& first = clouds[1]->points.front();
  EXPECT_NEAR(std::atan2(-first.y, first.x) * 180 / 3.14159265358979, 90.2, 0.3);
  // A VLP-32C decoding of VLP-16 packets is wrong but must not crash.
  EXPECT_NO_THROW(run_all(pcap_stage(file, ", model: vlp32c")));
  fs::remove(file);
}

std::string error_of(const std::string& yaml) {
  try {
    run_all(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// A capture cut short (the recorder crashed) is read up to the cut, as tcpdump reads it: the
// same scans as a capture that ended one packet earlier, and the cut named in the metrics.
TEST(PcapSource, TruncatedFileIsReadUpToTheCut) {
  fs::path file = synthetic_capture("truncated.pcap", 80);
  fs::resize_file(file, fs::file_size(file) - 600);  // the last record loses half its bytes
  fs::path shorter = synthetic_capture("shorter.pcap", 79);
  testing::StageHarness h(pcap_stage(file, ", min_range: 0.0"));
  const auto clouds = h.run_to_end<PointCloud>("cloud");
  const auto reference = run_all(pcap_stage(shorter, ", min_range: 0.0"));
  ASSERT_EQ(clouds.size(), reference.size());
  for (std::size_t i = 0; i < clouds.size(); ++i) EXPECT_EQ(clouds[i]->points.size(), reference[i]->points.size());
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_TRUE(m.at("incomplete").get<bool>()) << m.dump();
  EXPECT_EQ(m.at("truncated_at_byte").get<std::uint64_t>(), fs::file_size(shorter)) << m.dump();
  EXPECT_FALSE(run_all(pcap_stage(shorter)).empty());
  testing::StageHarness whole(pcap_stage(shorter));
  whole.run_to_end<PointCloud>("cloud");
  EXPECT_FALSE(whole.metrics()["stage"].at("incomplete").get<bool>());
  fs::remove(file);
  fs::remove(shorter);
}

TEST(PcapSource, RejectsFilesThatAreNotVelodyneCaptures) {
  fs::path text = temp_file("not.pcap");
  std::ofstream(text) << "hello, not a capture\n";
  std::string e = error_of(pcap_stage(text));
  EXPECT_NE(e.find(text.string() + ": cannot read as a pcap file"), std::string::npos) << e;
  fs::remove(text);

  PcapWriter w;
  std::vector<std::uint8_t> other(1206, 0);
  w.udp(1.0, 2368, other);  // right size, no block flags
  w.udp(1.1, 9999, other);
  fs::path foreign = temp_file("foreign.pcap");
  w.save(foreign);
  e = error_of(pcap_stage(foreign));
  EXPECT_NE(e.find("no Velodyne data packets to UDP port 2368"), std::string::npos) << e;
  e = error_of(pcap_stage(foreign, ", port: 9999"));
  EXPECT_NE(e.find("port 9999"), std::string::npos) << e;
  fs::remove(foreign);

  e = error_of(pcap_stage("/nonexistent/capture.pcap"));
  EXPECT_NE(e.find("/nonexistent/capture.pcap"), std::string::npos) << e;
  e = error_of(pcap_stage(kVeloViewPcap, ", min_range: 5, max_range: 2"));
  EXPECT_NE(e.find("min_range must be less than max_range"), std::string::npos) << e;
}

TEST(PcapSource, UnknownProductNeedsTheModel) {
  SpinningSensor s;
  PcapWriter w;
  auto packets = s.packets(3);
  for (auto& p : packets) p[velodyne::kProductIdOffset] = 0x21;  // HDL-32E id...
  packets[1] = packets[0];  // ...and no packet period to tell it by
  packets[2] = packets[0];
  for (std::size_t i = 0; i < packets.size(); ++i) w.udp(1.0 + i * 0.001, 2368, packets[i]);
  fs::path file = temp_file("unknown.pcap");
  w.save(file);
  std::string e = error_of(pcap_stage(file));
  EXPECT_NE(e.find("set the model"), std::string::npos) << e;
  EXPECT_FALSE(run_all(pcap_stage(file, ", model: vlp16")).empty());
  fs::remove(file);
}

}  // namespace
}  // namespace pnlidar
