#include "live_decoder.h"

#include <optional>

#include "pnlidar/velodyne/ros1_messages.hpp"

namespace pnlidar::plugins::ros_io {

namespace v = pnlidar::velodyne;

namespace {
const std::string kPointCloud2 = "sensor_msgs/PointCloud2";
const std::string kVelodyneScan = "velodyne_msgs/VelodyneScan";
}  // namespace

LiveDecoder::LiveDecoder(velodyne_io::DecodingSetup setup, std::string frame_id_override)
    : setup_(std::move(setup)), frame_id_override_(std::move(frame_id_override)) {}

DecodeOutcome LiveDecoder::decode(const pnlidar::roslive::RawMessage& m) {
  DecodeOutcome out;
  try {
    if (m.datatype == kPointCloud2) decode_cloud(m, out);
    else if (m.datatype == kVelodyneScan) decode_packets(m, out);
    else out.problem = "the topic carries " + m.datatype + ", not " + kPointCloud2 + " or " + kVelodyneScan;
  } catch (const std::exception& e) {  // a malformed message: MessageError, or a decoder's ParamError
    out.scans.clear();
    out.problem = e.what();
  }
  return out;
}

void LiveDecoder::decode_cloud(const pnlidar::roslive::RawMessage& m, DecodeOutcome& out) {
  v::ros1::PointCloud2 msg = v::ros1::parse_point_cloud2(m.bytes);
  scratch_.clear();
  v::ros1::CloudConversion c =
      v::ros1::convert_point_cloud2(msg, setup_.options.min_range_m, setup_.options.max_range_m, scratch_);
  out.invalid_points = c.skipped_invalid;
  auto cloud = std::make_shared<PointCloud>();
  velodyne_io::fill_cloud(scratch_, *cloud);
  cloud->header.sequence = scans_++;
  cloud->header.stamp = msg.header.stamp;
  cloud->header.sensor = frame_id_override_.empty() ? msg.header.frame_id : frame_id_override_;
  cloud->header.received = m.received;
  cloud->has_ring = c.has_ring;
  cloud->has_time = c.has_time;
  out.scans.push_back(std::move(cloud));
}

void LiveDecoder::decode_packets(const pnlidar::roslive::RawMessage& m, DecodeOutcome& out) {
  v::ros1::VelodyneScan scan = v::ros1::parse_velodyne_scan(m.bytes);
  packet_frame_id_ = frame_id_override_.empty() ? scan.header.frame_id : frame_id_override_;
  for (const auto& packet : scan.packets) {
    if (v::check_packet(packet.data)) {
      ++out.bad_packets;
      continue;
    }
    const v::PacketView view(packet.data);
    if (!assembler_) {
      // The model from the first valid packet (or the parameter / calibration).
      auto decoder = velodyne_io::make_decoder(setup_, view.product_id(), v::return_mode_of(view), std::nullopt,
                                               "packets on the topic");
      assembler_ = std::make_unique<v::FrameAssembler>(std::move(decoder), setup_.cut_angle_deg);
    }
    assembler_->add(view, packet.stamp, packets_++);
  }
  collect_rotations(m.received, out);
}

void LiveDecoder::collect_rotations(double received, DecodeOutcome& out) {
  while (assembler_ && assembler_->take(frame_)) {
    // The first rotation began before we listened: it is partial unless asked for.
    if (!frame_.complete() && !setup_.emit_partial) continue;
    auto cloud = std::make_shared<PointCloud>();
    velodyne_io::fill_cloud(frame_.points, *cloud);
    cloud->header.sequence = scans_++;
    cloud->header.stamp = frame_.stamp;
    cloud->header.sensor = packet_frame_id_;
    cloud->header.received = received;
    cloud->has_ring = cloud->has_time = true;
    out.scans.push_back(std::move(cloud));
  }
}

}  // namespace pnlidar::plugins::ros_io
