#include "scene_file.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace pnlidar::bev {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMagic = "pnlidar-bev-scene 1";

nlohmann::json xy(const Xy& p) { return {p.x, p.y}; }
Xy xy_of(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

nlohmann::json to_json(const Scene& s, const Style& st) {
  nlohmann::json boxes = nlohmann::json::array(), tracks = nlohmann::json::array(), path = nlohmann::json::array();
  for (const SceneBox& b : s.boxes) {
    nlohmann::json corners = nlohmann::json::array();
    for (const Xy& c : b.corners) corners.push_back(xy(c));
    boxes.push_back({{"corners", corners}, {"kind", int(b.kind)},
                     {"p", std::isfinite(b.probability) ? nlohmann::json(b.probability) : nlohmann::json(nullptr)}});
  }
  for (const SceneTrack& t : s.tracks) {
    nlohmann::json trail = nlohmann::json::array();
    for (const Xy& p : t.trail) trail.push_back(xy(p));
    tracks.push_back({{"id", t.id}, {"trail", trail}, {"v", xy(t.velocity)}, {"observed", t.observed}});
  }
  for (const Xy& p : s.sensor_path) path.push_back(xy(p));
  return {{"sequence", s.sequence}, {"stamp", s.stamp},     {"sensor", xy(s.sensor)},
          {"yaw", s.sensor_yaw},    {"path", path},         {"boxes", boxes},
          {"tracks", tracks},       {"truth", s.truth_known}, {"title", s.title},
          {"points", s.points.size()},
          {"style",
           {{"size", st.size_px}, {"range", st.range_m}, {"z_low", st.z_low}, {"z_high", st.z_high},
            {"legend", st.legend}, {"rings", st.ring_step_m}, {"max_trail_step", st.max_trail_step_m}}}};
}

SavedScene from_json(const nlohmann::json& j) {
  SavedScene out;
  Scene& s = out.scene;
  s.sequence = j.at("sequence").get<std::uint64_t>();
  s.stamp = j.at("stamp").get<double>();
  s.sensor = xy_of(j.at("sensor"));
  s.sensor_yaw = j.at("yaw").get<double>();
  for (const auto& p : j.at("path")) s.sensor_path.push_back(xy_of(p));
  for (const auto& b : j.at("boxes")) {
    SceneBox box;
    for (std::size_t k = 0; k < 4; ++k) box.corners[k] = xy_of(b.at("corners").at(k));
    const int kind = b.at("kind").get<int>();
    if (kind < 0 || kind > int(BoxKind::Truth)) throw std::runtime_error("a box of unknown kind " + std::to_string(kind));
    box.kind = BoxKind(kind);
    if (!b.at("p").is_null()) box.probability = b.at("p").get<float>();
    s.boxes.push_back(box);
  }
  for (const auto& t : j.at("tracks")) {
    SceneTrack track;
    track.id = t.at("id").get<std::int64_t>();
    for (const auto& p : t.at("trail")) track.trail.push_back(xy_of(p));
    track.velocity = xy_of(t.at("v"));
    track.observed = t.at("observed").get<bool>();
    s.tracks.push_back(std::move(track));
  }
  s.truth_known = j.at("truth").get<bool>();
  s.title = j.at("title").get<std::string>();
  const auto& st = j.at("style");
  out.style.size_px = st.at("size").get<int>();
  out.style.range_m = st.at("range").get<double>();
  out.style.z_low = st.at("z_low").get<float>();
  out.style.z_high = st.at("z_high").get<float>();
  out.style.legend = st.at("legend").get<bool>();
  out.style.ring_step_m = st.at("rings").get<double>();
  out.style.max_trail_step_m = st.at("max_trail_step").get<double>();
  return out;
}

}  // namespace

void write_scene_file(const fs::path& file, const Scene& scene, const Style& style) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kMagic << '\n' << to_json(scene, style).dump() << '\n';
    std::vector<float> xyz;
    xyz.reserve(scene.points.size() * 3);
    for (const ScenePoint& p : scene.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    out.write(reinterpret_cast<const char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(float)));
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, file);
}

SavedScene read_scene_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the scene file");
  std::string magic, header;
  if (!std::getline(in, magic) || magic != kMagic)
    throw std::runtime_error(file.string() + ": not a pnlidar bird's-eye scene (it does not start with '" + kMagic + "')");
  if (!std::getline(in, header)) throw std::runtime_error(file.string() + ": cut short before its header");
  SavedScene saved;
  std::size_t points = 0;
  try {
    const nlohmann::json j = nlohmann::json::parse(header);
    saved = from_json(j);
    points = j.at("points").get<std::size_t>();
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": a broken header: " + e.what());
  }
  std::vector<float> xyz(points * 3);
  in.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(float)));
  if (std::size_t(in.gcount()) != xyz.size() * sizeof(float))
    throw std::runtime_error(file.string() + ": cut short: " + std::to_string(points) + " points announced, " +
                             std::to_string(std::size_t(in.gcount()) / (3 * sizeof(float))) + " there");
  saved.scene.points.resize(points);
  for (std::size_t i = 0; i < points; ++i) saved.scene.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return saved;
}

}  // namespace pnlidar::bev
