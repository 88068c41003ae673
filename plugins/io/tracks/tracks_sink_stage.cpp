// sinks.tracks: a tracker's tracks in the MOTChallenge and KITTI-tracking text formats, for the
// tools the tracking community scores with.

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "core/track_formats.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/tracks.h"

namespace pnlidar::plugins {

namespace {

// World -> sensor frame on the ground plane: the inverse of the pose's yaw and position.
struct GroundFrame {
  double x = 0, y = 0, z = 0, yaw = 0;
  void to_sensor(double wx, double wy, double& sx, double& sy) const {
    const double dx = wx - x, dy = wy - y, c = std::cos(yaw), s = std::sin(yaw);
    sx = c * dx + s * dy, sy = -s * dx + c * dy;
  }
};

}  // namespace

class TracksSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Writes tracks as MOTChallenge (world ground plane) and KITTI-tracking (sensor frame) text files")
        .category(Category::Sink);
    c.input<TrackList>("tracks", "the tracks to write (e.g. trackers.ukf's people), every frame");
    c.param("dir", "tracks").doc("folder under the run's output folder");
    c.param("format", "both").choices({"mot", "kitti", "both"}).doc("tracks_mot.txt, tracks_kitti.txt, or both");
    c.param<bool>("coasting", true).doc("also write tracks that no cluster updated this frame (their prediction)");
    c.param("type", "Pedestrian").doc("the KITTI type written");
    c.param<double>("footprint", 0.6).above(0).unit("m").doc("MOT: the side of the square ground box around a track");
    c.param<double>("height", 1.7).above(0).unit("m").doc("KITTI: the box height");
    c.param<double>("width", 0.6).above(0).unit("m").doc("KITTI: the box width and length");
    c.param<double>("sensor_height", 0.0).unit("m")
        .doc("KITTI: the floor's height below the sensor, so that the box centre is at height/2 above the floor "
             "(0: the pose's z)");
  }

  void open(StageContext& ctx, const Params& p) override {
    const std::string format = p.get<std::string>("format");
    coasting_ = p.get<bool>("coasting");
    type_ = p.get<std::string>("type");
    size_.footprint = p.get<double>("footprint");
    size_.height = p.get<double>("height");
    size_.width = size_.length = p.get<double>("width");
    sensor_height_ = p.get<double>("sensor_height");
    if (ctx.output_dir().empty()) {
      ctx.log().warn("no --output folder: nothing is written");
      return;
    }
    const auto dir = ctx.output_dir() / p.get<std::string>("dir");
    std::filesystem::create_directories(dir);
    // Written frame by frame and flushed: a run cut short keeps every frame written so far.
    if (format != "kitti") open_file(mot_, dir / "tracks_mot.txt");
    if (format != "mot") open_file(kitti_, dir / "tracks_kitti.txt");
  }

  void process(FrameContext& f) override {
    const TrackList& tracks = f.in<TrackList>("tracks");
    if (!mot_.is_open() && !kitti_.is_open()) return;
    GroundFrame g;
    if (tracks.header.has_pose) {
      const Pose3& p = tracks.header.sensor_pose;
      g = {p.x, p.y, p.z, p.yaw};
    }
    const double floor = sensor_height_ > 0 ? -sensor_height_ : -g.z;
    for (const TrackState& t : tracks.tracks) {
      if (!coasting_ && t.now.cluster < 0) continue;
      track_formats::TrackRow row{tracks.header.sequence, t.id, t.now.x, t.now.y, 0, std::atan2(t.now.vy, t.now.vx)};
      if (mot_.is_open()) mot_ << track_formats::mot_line(row, size_) << '\n';
      if (kitti_.is_open()) {
        g.to_sensor(t.now.x, t.now.y, row.x, row.y);
        row.z = floor + 0.5 * size_.height;
        row.heading -= g.yaw;
        kitti_ << track_formats::kitti_line(row, size_, type_) << '\n';
      }
      ++rows_;
    }
    if (mot_.is_open()) mot_.flush();
    if (kitti_.is_open()) kitti_.flush();
  }

  nlohmann::json metrics() const override { return {{"kind", "sink"}, {"rows", rows_}}; }

 private:
  static void open_file(std::ofstream& out, const std::filesystem::path& file) {
    out.open(file, std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  }

  std::ofstream mot_, kitti_;
  bool coasting_ = true;
  std::string type_;
  track_formats::PersonSize size_;
  double sensor_height_ = 0;
  std::uint64_t rows_ = 0;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_tracks, "Tracks in the MOTChallenge and KITTI-tracking text formats") {
  registrar.add<pnlidar::plugins::TracksSink>("sinks.tracks");
}
