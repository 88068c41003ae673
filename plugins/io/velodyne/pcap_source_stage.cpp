// sources.pcap: Velodyne VLP-16 / VLP-32C packets from a pcap file, one PointCloud per rotation.

#include <memory>

#include "pnlidar/io/velodyne_pcap.hpp"
#include "decoding_params.hpp"

namespace pnlidar::plugins::velodyne_io {

class PcapSource : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Velodyne VLP-16 / VLP-32C packets from a pcap file, one cloud per rotation")
        .category(Category::Source);
    c.output<PointCloud>("cloud", "one rotation, in the sensor frame");
    c.required_path("file").doc("pcap or pcapng capture (Ethernet, VLAN, Linux cooked or raw IPv4)");
    c.param<std::int64_t>("port", 2368).range(1, 65535).doc("UDP destination port of the data packets");
    declare_decoding_params(c);
  }
  static void validate(const Params& p, std::vector<ParamIssue>& issues) { validate_decoding_params(p, issues); }

  void open(StageContext& ctx, const Params& p) override {
    setup_ = read_decoding_params(p);
    const std::string file = p.get<std::string>("file");
    const auto port = std::uint16_t(p.get<std::int64_t>("port"));
    velodyne::PcapSurvey survey;
    try {
      // One pass without decoding (milliseconds per 10k packets): the model and the frame count.
      survey = velodyne::survey_pcap(file, port, setup_.cut_angle_deg);
      reader_ = std::make_unique<velodyne::VelodynePcapReader>(file, port);
    } catch (const velodyne::PcapError& e) {
      throw ParamError("file", e.what());
    }
    if (survey.data_packets == 0)
      throw ParamError("file", file + ": no Velodyne data packets to UDP port " + std::to_string(port));
    auto decoder = make_decoder(setup_, *survey.product_id, *survey.return_mode, survey.packet_period_us, file);
    if (setup_.sensor.empty()) setup_.sensor = velodyne::to_string(decoder.model());
    assembler_ = std::make_unique<velodyne::FrameAssembler>(std::move(decoder), setup_.cut_angle_deg);
    const std::uint64_t rotations = survey.rotations;
    ctx.set_expected_frames(setup_.emit_partial ? rotations : (rotations > 2 ? rotations - 2 : 0));
    ctx.log().info("{}: {} data packets, {} rotations, {} return, {}", file, survey.data_packets, rotations,
                   velodyne::to_string(*survey.return_mode), assembler_->decoder().calibration().source);
  }

  void process(FrameContext& f) override {
    velodyne::Frame& frame = frame_;
    while (next_frame(f.stage(), frame)) {
      const std::uint64_t rotation = rotation_++;
      if (!frame.complete() && !setup_.emit_partial) continue;
      auto& cloud = f.emplace<PointCloud>("cloud");
      cloud.header.sequence = rotation;
      cloud.header.stamp = frame.stamp;
      cloud.header.sensor = setup_.sensor;
      cloud.has_ring = true;
      cloud.has_time = true;
      fill_cloud(frame.points, cloud);
      return;
    }
    f.end_of_stream();
  }

  void close(StageContext& ctx) override {
    if (!reader_) return;
    const auto& s = reader_->stats();
    if (s.bad_packets > 0)
      ctx.log().warn("{}: skipped {} datagrams to the data port that were not valid data packets",
                     reader_->file().string(), s.bad_packets);
  }

  // "incomplete": the file was cut short, and what came before the cut was read.
  nlohmann::json metrics() const override {
    if (!reader_) return nullptr;
    const auto& s = reader_->stats();
    nlohmann::json j = {{"kind", "source"},         {"file", reader_->file().string()}, {"records", s.records},
                        {"data_packets", s.data_packets}, {"bad_packets", s.bad_packets},    {"rotations", rotation_},
                        {"incomplete", s.truncated_at.has_value()}};
    if (s.truncated_at) j["truncated_at_byte"] = *s.truncated_at;
    return j;
  }

  void reset() override {
    reader_->rewind();
    assembler_->reset();
    rotation_ = 0;
    ended_ = false;
  }

 private:
  // Feeds packets until a frame is complete; false once the file is used up.
  bool next_frame(StageContext& ctx, velodyne::Frame& out) {
    velodyne::VelodynePcapReader::Packet packet;
    std::string skipped;
    while (!assembler_->ready() && !ended_) {
      skipped.clear();
      if (reader_->next(packet, &skipped)) {
        assembler_->add(velodyne::PacketView(packet.bytes), packet.capture_time, packet.record_index);
      } else {
        assembler_->finish();
        ended_ = true;
        if (const auto& cut = reader_->stats().truncated_at)
          ctx.log().warn("{}: the file is cut short at byte {} ({}); the {} records before it are read",
                         reader_->file().string(), *cut, reader_->stats().truncation, reader_->stats().records);
      }
      if (!skipped.empty() && reader_->stats().bad_packets <= kWarnings)
        ctx.log().warn("{}: {}: skipped", reader_->file().string(), skipped);
    }
    return assembler_->take(out);
  }

  static constexpr std::uint64_t kWarnings = 5;  // then only the count, at close
  DecodingSetup setup_;
  std::unique_ptr<velodyne::VelodynePcapReader> reader_;
  std::unique_ptr<velodyne::FrameAssembler> assembler_;
  velodyne::Frame frame_;  // reused: no allocation once its buffers have grown
  std::uint64_t rotation_ = 0;
  bool ended_ = false;
};

}  // namespace pnlidar::plugins::velodyne_io

PNLIDAR_PLUGIN(io_pcap, "Velodyne VLP-16 / VLP-32C pcap reader") {
  registrar.add<pnlidar::plugins::velodyne_io::PcapSource>("sources.pcap");
}
