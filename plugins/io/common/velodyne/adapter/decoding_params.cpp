#include "decoding_params.hpp"

#include <cstddef>
#include <cstring>

namespace pnlidar::plugins::velodyne_io {

static_assert(sizeof(velodyne::VelodynePoint) == sizeof(Point), "decoder and framework points must match");
static_assert(offsetof(velodyne::VelodynePoint, ring) == offsetof(Point, ring), "point layouts differ");

void declare_decoding_params(Contract& c) {
  c.param("model", "auto").choices({"auto", "vlp16", "vlp32c"})
      .doc("sensor model; auto: from the packets' product id (and packet rate), or from the calibration's laser count");
  c.path("calibration").doc("velodyne_pointcloud calibration YAML; empty: the built-in table of the model");
  c.param<double>("min_range", 0.4).at_least(0).unit("m").doc("returns nearer than this are dropped");
  c.param<double>("max_range", 130.0).above(0).unit("m").doc("returns farther than this are dropped");
  c.param<double>("cut_angle", 0.0).at_least(0).below(360).unit("deg")
      .doc("azimuth where a rotation ends and the next frame starts (0 = straight ahead, as VeloView)");
  c.param("returns", "all").choices({"all", "last", "strongest"})
      .doc("dual-return packets: all (the strongest only where it differs from the last), last, or strongest");
  c.param<bool>("emit_partial", true)
      .doc("emit the first and last rotations even though the recording starts or ends inside them (VeloView does)");
  c.param("sensor", "").doc("sensor name in the frame headers; empty: the model (vlp16, vlp32c)");
}

void validate_decoding_params(const Params& p, std::vector<ParamIssue>& issues) {
  if (p.get<double>("min_range") >= p.get<double>("max_range"))
    issues.push_back({"min_range", "min_range must be less than max_range"});
}

namespace {
velodyne::ReturnSelection selection(const std::string& s) {
  if (s == "last") return velodyne::ReturnSelection::Last;
  if (s == "strongest") return velodyne::ReturnSelection::Strongest;
  return velodyne::ReturnSelection::All;
}
}  // namespace

DecodingSetup read_decoding_params(const Params& p) {
  DecodingSetup s;
  s.model = p.get<std::string>("model");
  const std::string file = p.get<std::string>("calibration");
  if (!file.empty()) {
    try {
      s.calibration = velodyne::load_calibration_yaml(file);
    } catch (const std::exception& e) {
      throw ParamError("calibration", e.what());
    }
    const bool sixteen = s.calibration->size() == 16;
    if ((s.model == "vlp16" && !sixteen) || (s.model == "vlp32c" && sixteen))
      throw ParamError("calibration", file + " has " + std::to_string(s.calibration->size()) +
                                          " lasers, which does not fit model " + s.model);
  }
  s.options.min_range_m = p.get<double>("min_range");
  s.options.max_range_m = p.get<double>("max_range");
  s.options.returns = selection(p.get<std::string>("returns"));
  s.cut_angle_deg = p.get<double>("cut_angle");
  s.emit_partial = p.get<bool>("emit_partial");
  s.sensor = p.get<std::string>("sensor");
  return s;
}

velodyne::PacketDecoder make_decoder(const DecodingSetup& s, std::uint8_t product_id,
                                     velodyne::ReturnMode mode, std::optional<double> period_us,
                                     const std::string& where) {
  if (s.calibration) return velodyne::PacketDecoder(*s.calibration, s.options);
  velodyne::Model model;
  if (s.model == "vlp16") {
    model = velodyne::Model::Vlp16;
  } else if (s.model == "vlp32c") {
    model = velodyne::Model::Vlp32c;
  } else {
    velodyne::ModelGuess g = velodyne::guess_model(product_id, mode, period_us);
    if (!g.model) throw ParamError("model", where + ": " + g.error);
    model = *g.model;
  }
  return velodyne::PacketDecoder(velodyne::builtin_calibration(model), s.options);
}

void fill_cloud(const std::vector<velodyne::VelodynePoint>& points, PointCloud& cloud) {
  cloud.points.resize(points.size());
  if (!points.empty()) std::memcpy(cloud.points.data(), points.data(), points.size() * sizeof(Point));
}

}  // namespace pnlidar::plugins::velodyne_io
