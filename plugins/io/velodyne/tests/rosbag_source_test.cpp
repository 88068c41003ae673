#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/velodyne/frame_assembler.hpp"
#include "ros1_writer.hpp"
#include "synthetic_packets.hpp"
#ifdef PNLIDAR_TEST_WITH_PCAP
#include "pnlidar/io/velodyne_pcap.hpp"
#endif

// A message rosbag writes as given: datatype, md5sum and the serialized bytes.
struct RawRosMessage {
  std::string datatype, md5sum;
  std::vector<std::uint8_t> bytes;
};

namespace ros::message_traits {
template <>
struct MD5Sum<RawRosMessage> {
  static const char* value(const RawRosMessage& m) { return m.md5sum.c_str(); }
  static const char* value() { return "*"; }
};
template <>
struct DataType<RawRosMessage> {
  static const char* value(const RawRosMessage& m) { return m.datatype.c_str(); }
  static const char* value() { return "*"; }
};
template <>
struct Definition<RawRosMessage> {
  static const char* value(const RawRosMessage&) { return ""; }
  static const char* value() { return ""; }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<RawRosMessage> {
  template <typename Stream>
  static void write(Stream& s, const RawRosMessage& m) {
    std::memcpy(s.advance(std::uint32_t(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  static std::uint32_t serializedLength(const RawRosMessage& m) { return std::uint32_t(m.bytes.size()); }
};
}  // namespace ros::serialization

namespace pnlidar {
namespace {

namespace fs = std::filesystem;
namespace vt = velodyne::testing;

const fs::path kVeloViewPcap = fs::path(PNLIDAR_SHARED_DATA_DIR) / "vlp16_pcap/vlp-16-test-90deg-1-50-frames.pcap";

fs::path temp_bag(const std::string& name) {
  return fs::temp_directory_path() / ("pnlidar_velodyne_" + std::to_string(::getpid()) + "_" + name + ".bag");
}

RawRosMessage scan_message(double stamp, const std::vector<vt::PacketBytes>& packets, std::size_t from,
                           std::size_t count, const std::vector<double>& packet_stamps) {
  vt::Ros1Writer w;
  w.header(0, stamp, "velodyne").value(std::uint32_t(count));
  for (std::size_t i = from; i < from + count; ++i) w.time(packet_stamps[i]).raw(packets[i].data(), packets[i].size());
  return {"velodyne_msgs/VelodyneScan", "50804fc9533a0e579e6322c04ae70566", w.bytes};
}

// Writes packets as VelodyneScan messages of `per_message` packets each.
void write_scans(rosbag::Bag& bag, const std::vector<vt::PacketBytes>& packets, const std::vector<double>& stamps,
                 std::size_t per_message) {
  for (std::size_t i = 0; i < packets.size(); i += per_message) {
    const std::size_t n = std::min(per_message, packets.size() - i);
    bag.write("/velodyne_packets", ros::Time(stamps[i + n - 1]), scan_message(stamps[i], packets, i, n, stamps));
  }
}

std::vector<std::shared_ptr<const PointCloud>> run_all(const std::string& yaml) {
  testing::StageHarness h(yaml);
  return h.run_to_end<PointCloud>("cloud");
}

std::string bag_stage(const fs::path& file, const std::string& extra = "") {
  return "type: sources.rosbag\nparams: {file: '" + file.string() + "'" + extra + "}\n";
}

std::string error_of(const std::string& yaml) {
  try {
    run_all(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RosbagSource, VelodyneScanPacketsWithOdometry) {
  vt::SpinningSensor sensor;
  sensor.start_azimuth_deg = 250;
  const int n = 200;  // 250 to 1206 deg: cuts at 360, 720 and 1080
  auto packets = sensor.packets(n);
  std::vector<double> stamps;
  for (int i = 0; i < n; ++i) stamps.push_back(50.0 + i * sensor.packet_period_us() * 1e-6);
  fs::path file = temp_bag("scans");
  {
    rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
    write_scans(bag, packets, stamps, 75);
    // The robot drives along x at 1 m/s, odometry at 50 Hz for the first 0.1 s.
    for (int k = 0; k <= 5; ++k) {
      const double t = 50.0 + 0.02 * k;
      bag.write("/odom", ros::Time(t), RawRosMessage{"nav_msgs/Odometry", "cd5e73d190d741a2f92e81eda573aca7",
                                                   vt::odometry(t, t - 50.0, 0.0, 0.3)});
    }
  }
  auto clouds = run_all(bag_stage(file, ", odom_topic: /odom, sensor_offset: [0.1, 0, 0.8]"));
  // The same frames as the assembler makes of the same packets.
  velodyne::FrameAssembler a(velodyne::PacketDecoder(velodyne::builtin_calibration(velodyne::Model::Vlp16), {}), 0.0);
  std::vector<std::size_t> expected;
  velodyne::Frame f;
  for (int i = 0; i < n; ++i) {
    a.add(velodyne::PacketView(packets[std::size_t(i)]), stamps[std::size_t(i)], std::uint64_t(i));
    while (a.take(f)) expected.push_back(f.points.size());
  }
  a.finish();
  while (a.take(f)) expected.push_back(f.points.size());
  ASSERT_EQ(expected.size(), 4u);
  ASSERT_EQ(clouds.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(clouds[i]->points.size(), expected[i]) << i;
  // Frame 1 starts at the first cut, 110 deg of rotation (23 packets) in: pose x = its time.
  const auto& h = clouds[1]->header;
  EXPECT_EQ(h.sequence, 1u);
  EXPECT_EQ(h.sensor, "vlp16");
  ASSERT_TRUE(h.has_pose);
  EXPECT_NEAR(h.sensor_pose.x, (h.stamp - 50.0) + 0.1 * std::cos(0.3), 0.011);  // the nearest 50 Hz sample
  EXPECT_NEAR(h.sensor_pose.y, 0.1 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(h.sensor_pose.z, 0.8, 1e-9);
  EXPECT_NEAR(h.sensor_pose.yaw, 0.3, 1e-9);
  // Frame 2 starts 0.03 s after the last odometry sample: with a tolerance of 0.5 s it takes
  // that sample, with 0.01 s none.
  EXPECT_TRUE(clouds[2]->header.has_pose);
  EXPECT_NEAR(clouds[2]->header.sensor_pose.x, 0.1 + 0.1 * std::cos(0.3), 1e-9);
  auto strict = run_all(bag_stage(file, ", odom_topic: /odom, pose_tolerance: 0.01"));
  ASSERT_EQ(strict.size(), 4u);
  EXPECT_FALSE(strict[2]->header.has_pose);
  EXPECT_TRUE(strict[0]->header.has_pose);
  auto whole = run_all(bag_stage(file, ", emit_partial: false"));
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_FALSE(whole[0]->header.has_pose);
  fs::remove(file);
}

#ifdef PNLIDAR_TEST_WITH_PCAP
TEST(RosbagSource, RealPacketsReadAsFromThePcap) {
  if (!fs::exists(kVeloViewPcap)) GTEST_SKIP() << "no VeloView test recording at " << kVeloViewPcap;
  velodyne::VelodynePcapReader reader(kVeloViewPcap, 2368);
  std::vector<vt::PacketBytes> packets;
  std::vector<double> stamps;
  velodyne::VelodynePcapReader::Packet p;
  while (reader.next(p)) {
    vt::PacketBytes b;
    std::copy(p.bytes.begin(), p.bytes.end(), b.begin());
    packets.push_back(b);
    stamps.push_back(p.capture_time);
  }
  fs::path file = temp_bag("veloview");
  {
    rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    write_scans(bag, packets, stamps, 38);  // messages that do not follow the rotations
  }
  auto from_bag = run_all(bag_stage(file));
  auto from_pcap = run_all("type: sources.pcap\nparams: {file: '" + kVeloViewPcap.string() + "'}\n");
  ASSERT_EQ(from_bag.size(), 52u);
  ASSERT_EQ(from_pcap.size(), 52u);
  for (std::size_t i = 0; i < 52; ++i) {
    ASSERT_EQ(from_bag[i]->points.size(), from_pcap[i]->points.size()) << i;
    EXPECT_EQ(std::memcmp(from_bag[i]->points.data(), from_pcap[i]->points.data(),
                          from_bag[i]->points.size() * sizeof(Point)), 0) << i;
    EXPECT_DOUBLE_EQ(from_bag[i]->header.stamp, from_pcap[i]->header.stamp);
  }
  EXPECT_EQ(from_bag[16]->points.size(), 13860u);
  fs::remove(file);
}
#endif

TEST(RosbagSource, PointCloud2WithTfPoses) {
  fs::path file = temp_bag("clouds");
  {
    rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) {
      const double t = 10.0 + 0.1 * k;
      vt::Ros1Writer tf;
      tf.value(std::uint32_t(2));
      tf.header(0, t, "odom").string("base_link").pose(2.0 * k, 0, 0, 0, 0, 0, 1);
      tf.header(0, t, "base_link").string("velodyne").pose(0, 0, 0.8, 0, 0, 0, 1);
      bag.write("/tf", ros::Time(t), RawRosMessage{"tf2_msgs/TFMessage", "94810edda583a504dfda3829e70d7eec", tf.bytes});
      // x y z intensity (float32), ring (uint16), time (float32); the second point is NaN.
      std::vector<std::uint8_t> data(2 * 22);
      const float pts[2][4] = {{1.0f + k, 2.0f, 0.5f, 30.0f}, {std::nanf(""), 0, 0, 0}};
      for (int i = 0; i < 2; ++i) {
        std::memcpy(&data[std::size_t(i) * 22], pts[i], 16);
        const std::uint16_t ring = 7;
        std::memcpy(&data[std::size_t(i) * 22 + 16], &ring, 2);
        const float time = 0.01f;
        std::memcpy(&data[std::size_t(i) * 22 + 18], &time, 4);
      }
      auto msg = vt::point_cloud2(t + 0.01, {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}, {"time", 18, 7}},
                                  22, 2, data);
      bag.write("/points", ros::Time(t + 0.02), RawRosMessage{"sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181", msg});
    }
  }
  auto clouds = run_all(bag_stage(file, ", odom_frame: odom, base_frame: /base_link, pose_match: before"));
  ASSERT_EQ(clouds.size(), 3u);
  const PointCloud& c = *clouds[2];
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_FLOAT_EQ(c.points[0].x, 3.0f);
  EXPECT_EQ(c.points[0].ring, 7);
  EXPECT_FLOAT_EQ(c.points[0].intensity, 30.0f);
  EXPECT_TRUE(c.has_ring && c.has_time);
  EXPECT_EQ(c.header.sensor, "velodyne");
  EXPECT_NEAR(c.header.stamp, 10.21, 1e-6);
  ASSERT_TRUE(c.header.has_pose);
  EXPECT_DOUBLE_EQ(c.header.sensor_pose.x, 4.0);  // odom -> base_link only; the other transform is ignored
  EXPECT_DOUBLE_EQ(c.header.sensor_pose.z, 0.0);
  EXPECT_EQ(clouds[1]->header.sequence, 1u);
  fs::remove(file);
}

TEST(RosbagSource, ClearErrorsForBadBags) {
  fs::path text = temp_bag("text");
  std::ofstream(text) << "not a bag";
  std::string e = error_of(bag_stage(text));
  EXPECT_NE(e.find(text.string() + ": cannot read as a ROS 1 bag"), std::string::npos) << e;
  fs::remove(text);

  vt::SpinningSensor sensor;
  auto packets = sensor.packets(4);
  std::vector<double> stamps = {1.0, 1.001, 1.002, 1.003};
  fs::path file = temp_bag("bad");
  {
    rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
    write_scans(bag, packets, stamps, 2);
    RawRosMessage cut = scan_message(2.0, packets, 0, 2, stamps);
    cut.bytes.resize(cut.bytes.size() - 100);  // a truncated message
    bag.write("/velodyne_packets", ros::Time(2.0), cut);
    bag.write("/odom", ros::Time(2.0), RawRosMessage{"std_msgs/String", "992ce8a1687cec8c8bd883ec73ca41d1", {0, 0, 0, 0}});
  }
  e = error_of(bag_stage(file));
  EXPECT_NE(e.find(file.string() + ": /velodyne_packets message 2"), std::string::npos) << e;
  EXPECT_NE(e.find("more than the message holds"), std::string::npos) << e;
  e = error_of(bag_stage(file, ", topic: /points"));
  EXPECT_NE(e.find("has no topic /points; it has /velodyne_packets (velodyne_msgs/VelodyneScan), /odom (std_msgs/String)"),
            std::string::npos) << e;
  e = error_of(bag_stage(file, ", topic: /odom"));
  EXPECT_NE(e.find("/odom carries std_msgs/String"), std::string::npos) << e;
  e = error_of(bag_stage(file, ", odom_topic: /odom"));
  EXPECT_NE(e.find("a nav_msgs/Odometry topic is needed"), std::string::npos) << e;
  e = error_of(bag_stage(file, ", odom_frame: odom"));
  EXPECT_NE(e.find("odom_frame and base_frame are set together"), std::string::npos) << e;
  fs::remove(file);
}

}  // namespace
}  // namespace pnlidar

namespace pnlidar {
namespace {

double in_order(int k) { return 1.0 + 0.1 * k; }

// A bag of 20 PointCloud2 scans of 200 points each (scan k's points at x = k + 1 m, stamped
// time_of(k)), written in chunks of about 8 kB, `compression` none, lz4 or bz2.
fs::path cloud_bag(const std::string& name, rosbag::compression::CompressionType compression,
                   double (*time_of)(int) = in_order) {
  fs::path file = temp_bag(name);
  rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
  bag.setCompression(compression);
  bag.setChunkThreshold(8 * 1024);
  for (int k = 0; k < 20; ++k) {
    std::vector<std::uint8_t> data;
    for (int i = 0; i < 200; ++i) {
      const float xyz[3] = {float(k + 1), 0.01f * float(i), 0.0f};
      const auto* b = reinterpret_cast<const std::uint8_t*>(xyz);
      data.insert(data.end(), b, b + 12);
    }
    auto msg = vt::point_cloud2(time_of(k), {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}}, 12, 200, data);
    bag.write("/points", ros::Time(time_of(k)), RawRosMessage{"sensor_msgs/PointCloud2",
                                                              "1158d486dd51d683ce2f1be655c3c181", msg});
  }
  bag.close();
  return file;
}

// Every scan read equals the one written at its place: the first `n` of the 20.
void expect_first_scans(const std::vector<std::shared_ptr<const PointCloud>>& clouds) {
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    ASSERT_EQ(clouds[k]->points.size(), 200u) << k;
    EXPECT_FLOAT_EQ(clouds[k]->points[0].x, float(k + 1)) << k;
  }
}

}  // namespace

// A recording that did not end (killed, disk full) has no index and may stop inside a record:
// it is read record by record, every complete scan before the cut.
TEST(RosbagSource, UnindexedOrTruncatedBagsAreReadUpToTheCut) {
  for (auto compression : {rosbag::compression::Uncompressed, rosbag::compression::LZ4}) {
    SCOPED_TRACE(compression == rosbag::compression::LZ4 ? "lz4" : "uncompressed");
    const fs::path file = cloud_bag("cut", compression);
    const auto whole = run_all(bag_stage(file));
    ASSERT_EQ(whole.size(), 20u);
    const auto size = fs::file_size(file);
    std::size_t previous = 20;
    // From "only the index lost" to "half the bag lost".
    for (double keep : {0.97, 0.75, 0.5}) {
      fs::path cut = temp_bag("cut_copy");
      fs::copy_file(file, cut, fs::copy_options::overwrite_existing);
      fs::resize_file(cut, std::uintmax_t(double(size) * keep));
      testing::StageHarness h(bag_stage(cut));
      const auto clouds = h.run_to_end<PointCloud>("cloud");
      const nlohmann::json m = h.metrics()["stage"];
      EXPECT_FALSE(m.at("indexed").get<bool>()) << m.dump();
      EXPECT_TRUE(m.at("incomplete").get<bool>()) << m.dump();
      EXPECT_LE(m.at("truncated_at_byte").get<std::uint64_t>(), fs::file_size(cut));
      expect_first_scans(clouds);
      EXPECT_LE(clouds.size(), previous);  // less kept, fewer scans
      EXPECT_GE(clouds.size(), std::size_t(keep * 20) - 4) << "complete scans before the cut were lost";
      previous = clouds.size();
      fs::remove(cut);
    }
    fs::remove(file);
  }
}

// librosbag_storage follows a bag's index unchecked (fuzzing found it reading past its
// buffers): a bag whose index position points inside a record is read record by record.
TEST(RosbagSource, ABagWhoseIndexDoesNotMatchItsRecordsIsReadRecordByRecord) {
  const fs::path file = cloud_bag("bad_index", rosbag::compression::Uncompressed);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = bytes.find("index_pos=");
  ASSERT_NE(at, std::string::npos);
  std::uint64_t index_pos = 0;
  std::memcpy(&index_pos, bytes.data() + at + 10, 8);
  ++index_pos;  // one byte into the first index record
  std::memcpy(bytes.data() + at + 10, &index_pos, 8);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }
  testing::StageHarness h(bag_stage(file));
  const auto clouds = h.run_to_end<PointCloud>("cloud");
  const nlohmann::json m = h.metrics()["stage"];
  EXPECT_FALSE(m.at("indexed").get<bool>()) << m.dump();
  EXPECT_FALSE(m.at("incomplete").get<bool>()) << m.dump();
  ASSERT_EQ(clouds.size(), 20u);
  expect_first_scans(clouds);
  fs::remove(file);
}

// An indexed bag is read in time order, as rosbag reads it, whatever order it was written in.
TEST(RosbagSource, AnIndexedBagIsReadInTimeOrder) {
  for (auto compression : {rosbag::compression::Uncompressed, rosbag::compression::LZ4, rosbag::compression::BZ2}) {
    SCOPED_TRACE(int(compression));
    // The second ten scans written carry the earlier times.
    const fs::path file = cloud_bag("time_order", compression, [](int k) { return k < 10 ? 3.0 + 0.1 * k : 1.0 + 0.1 * k; });
    testing::StageHarness h(bag_stage(file));
    const auto clouds = h.run_to_end<PointCloud>("cloud");
    EXPECT_TRUE(h.metrics()["stage"].at("indexed").get<bool>());
    ASSERT_EQ(clouds.size(), 20u);
    for (std::size_t i = 0; i < 20; ++i) {
      const int k = i < 10 ? int(i) + 10 : int(i) - 10;
      EXPECT_FLOAT_EQ(clouds[i]->points[0].x, float(k + 1)) << i;
    }
    fs::remove(file);
  }
}

namespace {

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

// Where the data of each top-level record with this op starts (and its size).
std::vector<std::pair<std::size_t, std::uint32_t>> records_with_op(const std::string& bytes, char op) {
  std::vector<std::pair<std::size_t, std::uint32_t>> out;
  const std::string op_field = std::string("op=") + op;
  for (std::size_t pos = 13; pos + 8 <= bytes.size();) {
    std::uint32_t hlen = 0, dlen = 0;
    std::memcpy(&hlen, bytes.data() + pos, 4);
    std::memcpy(&dlen, bytes.data() + pos + 4 + hlen, 4);
    const std::size_t data = pos + 4 + hlen + 4;
    if (bytes.substr(pos + 4, hlen).find(op_field) != std::string::npos) out.emplace_back(data, dlen);
    pos = data + dlen;
  }
  return out;
}

}  // namespace

// Opening an indexed bag reads no chunk: a chunk that does not decompress, or an index entry
// that points at no message, is found when its messages are reached, and the error names the
// file, the message and the chunk.
TEST(RosbagSource, ACorruptChunkOfAnIndexedBagIsFoundWhereItIsRead) {
  const fs::path file = cloud_bag("bad_chunk", rosbag::compression::LZ4);
  std::string bytes = read_bytes(file);
  const auto chunks = records_with_op(bytes, 0x05);
  ASSERT_GE(chunks.size(), 3u);
  const auto [data, size] = chunks[2];
  for (std::size_t i = data + size / 4; i < data + size / 2; ++i) bytes[i] = char(bytes[i] ^ 0x5a);
  write_bytes(file, bytes);
  std::string e = error_of(bag_stage(file));
  EXPECT_NE(e.find(file.string() + ": message "), std::string::npos) << e;
  EXPECT_NE(e.find("a lz4 chunk at byte"), std::string::npos) << e;
  EXPECT_NE(e.find("does not decompress"), std::string::npos) << e;

  // An uncompressed bag whose first index entry points one byte past its message.
  const fs::path plain = cloud_bag("bad_entry", rosbag::compression::Uncompressed);
  bytes = read_bytes(plain);
  const auto index = records_with_op(bytes, 0x04);
  ASSERT_FALSE(index.empty());
  std::uint32_t offset = 0;
  std::memcpy(&offset, bytes.data() + index[0].first + 8, 4);  // entry: sec, nsec, offset
  ++offset;
  std::memcpy(bytes.data() + index[0].first + 8, &offset, 4);
  write_bytes(plain, bytes);
  e = error_of(bag_stage(plain));
  EXPECT_NE(e.find(plain.string() + ": message 0: the index points at byte " + std::to_string(offset)),
            std::string::npos) << e;
  EXPECT_NE(e.find("where no message of its connection starts"), std::string::npos) << e;
  fs::remove(file);
  fs::remove(plain);
}

// A chunk's claimed size is not allocated on trust (the fuzzer's 12 kB bag claimed 67 MB of
// bz2 and took 0.4 s): lz4 holds at most about 255 bytes a compressed byte, and bz2 is
// decompressed into a buffer that grows with what comes out.
TEST(RosbagSource, AChunkThatClaimsMoreThanItCanHoldIsRefused) {
  const fs::path file = cloud_bag("claims", rosbag::compression::LZ4);
  std::string bytes = read_bytes(file);
  const std::size_t at = bytes.find("size=", records_with_op(bytes, 0x05)[0].first - 200);
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t claim = 1u << 30;
  std::memcpy(bytes.data() + at + 5, &claim, 4);
  write_bytes(file, bytes);
  const std::string e = error_of(bag_stage(file));
  EXPECT_NE(e.find(file.string() + ": message 0: a lz4 chunk at byte"), std::string::npos) << e;
  EXPECT_NE(e.find("claims 1073741824 bytes from"), std::string::npos) << e;
  EXPECT_NE(e.find("more than lz4 can hold"), std::string::npos) << e;
  fs::remove(file);
}

TEST(RosbagSource, ABagCutInsideItsHeaderIsNotABag) {
  const fs::path file = cloud_bag("header", rosbag::compression::Uncompressed);
  fs::resize_file(file, 20);
  const std::string e = error_of(bag_stage(file));
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("cannot read as a ROS 1 bag"), std::string::npos) << e;
  fs::remove(file);
}

}  // namespace pnlidar
