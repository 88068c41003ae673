#pragma once

// The parameters sources.pcap and sources.rosbag share: sensor model, calibration, range
// filter, frame cut and return selection; and the copy of a decoded frame into a PointCloud.

#include <optional>
#include <string>
#include <vector>

#include "pnlidar/plugin.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/velodyne/frame_assembler.hpp"

namespace pnlidar::plugins::velodyne_io {

void declare_decoding_params(Contract& c);
void validate_decoding_params(const Params& p, std::vector<ParamIssue>& issues);

struct DecodingSetup {
  std::string model;        // auto, vlp16 or vlp32c
  std::optional<velodyne::Calibration> calibration;  // from the `calibration` file
  velodyne::DecoderOptions options;
  double cut_angle_deg = 0;
  bool emit_partial = true;
  std::string sensor;       // the header's sensor name; empty: the model's name
};
// Throws ParamError for an unreadable calibration file.
DecodingSetup read_decoding_params(const Params& p);

// The decoder for packets with this product id, return mode and packet period: the
// calibration file if given, else the built-in table of the model (the `model` parameter,
// or, for auto, what the packets say). Throws ParamError when the model cannot be told or
// contradicts the calibration. `where` names the input in messages.
velodyne::PacketDecoder make_decoder(const DecodingSetup& s, std::uint8_t product_id,
                                     velodyne::ReturnMode mode, std::optional<double> period_us,
                                     const std::string& where);

// Copies the points in bulk (same 24-byte layout) and fills the header.
void fill_cloud(const std::vector<velodyne::VelodynePoint>& points, PointCloud& cloud);

}  // namespace pnlidar::plugins::velodyne_io
