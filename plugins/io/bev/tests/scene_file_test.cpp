// Saved bird's-eye frames: what is written reads back the same and draws the same pixels; files
// that are not scenes, cut short or broken are refused with their name.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/bev_renderer.h"
#include "core/scene_file.h"

namespace pnlidar::bev {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pnlidar_scene_file_test";
  fs::create_directories(dir);
  return dir / name;
}

Scene sample() {
  Scene s;
  s.sequence = 123;
  s.stamp = 12.3;
  s.sensor = {1, 2};
  s.sensor_yaw = 0.4;
  s.sensor_path = {{0, 0}, {1, 2}};
  for (int i = 0; i < 300; ++i) s.points.push_back({float(i % 30) * 0.5f - 7, float(i / 30) - 5, float(i % 9) * 0.2f - 1});
  s.boxes.push_back({{Xy{2, 2}, Xy{3, 2}, Xy{3, 3}, Xy{2, 3}}, BoxKind::Detection, 0.8f});
  s.boxes.push_back({{Xy{-2, 2}, Xy{-1, 2}, Xy{-1, 3}, Xy{-2, 3}}, BoxKind::Cluster});
  SceneTrack t;
  t.id = 5, t.trail = {{4, 4}, {4.1, 4.2}}, t.velocity = {1, 2}, t.observed = false;
  s.tracks.push_back(t);
  s.truth_known = false;
  s.title = "it's a test";
  return s;
}

TEST(SceneFile, ReadsBackWhatWasWrittenAndDrawsTheSamePixels) {
  Style style;
  style.size_px = 320, style.range_m = 12, style.z_low = -0.5f, style.legend = false;
  const Scene s = sample();
  const fs::path file = scratch("a.bev");
  write_scene_file(file, s, style);
  const SavedScene back = read_scene_file(file);
  EXPECT_EQ(back.scene.sequence, 123u);
  EXPECT_EQ(back.scene.points.size(), 300u);
  EXPECT_EQ(back.scene.boxes.size(), 2u);
  EXPECT_TRUE(std::isnan(back.scene.boxes[1].probability));
  EXPECT_EQ(back.scene.tracks[0].observed, false);
  EXPECT_EQ(back.scene.title, "it's a test");
  EXPECT_EQ(back.style.size_px, 320);
  cv::Mat a, b;
  BevRenderer(style).render(s, a);
  BevRenderer(back.style).render(back.scene, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(SceneFile, RefusesWhatIsNotASceneOrIsCutShort) {
  const fs::path file = scratch("b.bev");
  write_scene_file(file, sample(), Style{});
  const std::string whole = [&] {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  auto expect_error = [&](const std::string& bytes, const std::string& words) {
    const fs::path bad = scratch("bad.bev");
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << bytes;
    try {
      read_scene_file(bad);
      ADD_FAILURE() << "expected an error mentioning " << words;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error("PNG\n", "not a pnlidar bird's-eye scene");
  expect_error(whole.substr(0, whole.size() - 100), "cut short");
  expect_error("pnlidar-bev-scene 1\n{\"sequence\": 1}\n", "broken header");
  expect_error("pnlidar-bev-scene 1\n", "cut short before its header");
  EXPECT_THROW(read_scene_file(scratch("missing.bev")), std::runtime_error);
}

}  // namespace
}  // namespace pnlidar::bev
