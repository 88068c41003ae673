#include "refine_scenes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pnlidar::refine::testing {

namespace {
constexpr float kStep = 0.03f;  // surface sampling, metres
// Keeps a surface point only if its outward normal (nx, ny) faces the sensor at the origin.
bool faces_sensor(float x, float y, float nx, float ny) { return nx * -x + ny * -y > 0; }
}  // namespace

std::vector<std::uint32_t> Scene::points_of(std::initializer_list<std::int32_t> ids) const {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < object.size(); ++i)
    if (std::find(ids.begin(), ids.end(), object[i]) != ids.end()) out.push_back(std::uint32_t(i));
  return out;
}

std::int32_t Scene::add_person(float x, float y, float height, float base) {
  const std::int32_t id = objects++;
  for (float z = base + 0.02f; z <= base + height; z += 0.05f) {
    const float radius = z > base + height - 0.25f ? 0.1f : 0.2f;
    for (float a = 0; a < 2 * std::numbers::pi_v<float>; a += kStep / radius) {
      const float nx = std::cos(a), ny = std::sin(a);
      const float px = x + radius * nx, py = y + radius * ny;
      if (!faces_sensor(px, py, nx, ny)) continue;
      xyz.insert(xyz.end(), {px, py, z});
      object.push_back(id);
    }
  }
  return id;
}

std::int32_t Scene::add_wall(float x0, float y0, float x1, float y1, float height) {
  const std::int32_t id = objects++;
  const float length = std::hypot(x1 - x0, y1 - y0);
  for (float t = 0; t <= length; t += kStep)
    for (float z = kFloor + 0.02f; z <= kFloor + height; z += 0.05f) {
      xyz.insert(xyz.end(), {x0 + (x1 - x0) * t / length, y0 + (y1 - y0) * t / length, z});
      object.push_back(id);
    }
  return id;
}

std::int32_t Scene::add_box(float cx, float cy, float sx, float sy, float height, float base) {
  const std::int32_t id = objects++;
  const float x0 = cx - sx / 2, x1 = cx + sx / 2, y0 = cy - sy / 2, y1 = cy + sy / 2;
  auto face = [&](float ax, float ay, float bx, float by, float nx, float ny) {
    const float length = std::hypot(bx - ax, by - ay);
    for (float t = 0; t <= length; t += kStep) {
      const float px = ax + (bx - ax) * t / length, py = ay + (by - ay) * t / length;
      if (!faces_sensor(px, py, nx, ny)) continue;
      for (float z = base + 0.02f; z <= base + height; z += 0.05f) {
        xyz.insert(xyz.end(), {px, py, z});
        object.push_back(id);
      }
    }
  };
  face(x0, y0, x1, y0, 0, -1), face(x0, y1, x1, y1, 0, 1), face(x0, y0, x0, y1, -1, 0), face(x1, y0, x1, y1, 1, 0);
  for (float px = x0; px <= x1; px += kStep)  // the top
    for (float py = y0; py <= y1; py += kStep) {
      xyz.insert(xyz.end(), {px, py, base + height});
      object.push_back(id);
    }
  return id;
}

std::int32_t Scene::add_floor(float x, float y, float radius) {
  const std::int32_t id = objects++;
  for (float px = x - radius; px <= x + radius; px += 2 * kStep)
    for (float py = y - radius; py <= y + radius; py += 2 * kStep) {
      if (std::hypot(px - x, py - y) > radius) continue;
      // Floor noise of a few millimetres, deterministic.
      xyz.insert(xyz.end(), {px, py, kFloor + 0.004f * std::sin(37 * px + 11 * py)});
      object.push_back(id);
    }
  return id;
}

clustering::Clusters clusters_of(const std::vector<std::vector<std::uint32_t>>& lists) {
  clustering::Clusters c;
  for (const auto& l : lists) {
    c.indices.insert(c.indices.end(), l.begin(), l.end());
    c.offsets.push_back(std::uint32_t(c.indices.size()));
  }
  return c;
}

Match best_match(const Scene& s, const clustering::Clusters& out, std::int32_t object) {
  const double total = double(std::count(s.object.begin(), s.object.end(), object));
  Match best;
  std::size_t best_count = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::size_t mine = 0;
    for (std::uint32_t i : out.members(k)) mine += s.object[i] == object ? 1 : 0;
    if (mine > best_count) {
      best_count = mine;
      best = {k, double(mine) / total, double(mine) / double(out.members(k).size())};
    }
  }
  return best;
}

}  // namespace pnlidar::refine::testing
