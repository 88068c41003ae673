#pragma once

// A small ray caster for the ground tests: a VLP-16-like sensor (16 beams from -15 to +15 deg,
// 0.4 deg columns) over a terrain given as a height field, with vertical cylinders (people,
// poles) and boxes standing on it. The sensor can be pitched and rolled. Every point says
// what it hit, so the tests can score ground removal exactly.

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace pnlidar::test {

struct ScanPoint {
  float x, y, z;
  bool terrain;       // the ray hit the terrain (else an obstacle)
  float height;       // above the terrain under the hit, m (world vertical)
};

struct Cylinder {
  double x, y, radius, height;  // stands on the terrain under its centre
};

struct Box {
  double x0, x1, y0, y1, top;  // a block from the terrain up to `top` above the terrain at its centre
};

struct Scene {
  double mount_height = 0.8;             // sensor above the terrain under it
  double pitch_deg = 0, roll_deg = 0;    // sensor attitude
  std::function<double(double, double)> terrain = [](double, double) { return 0.0; };  // world z of the ground
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;
  double noise = 0.01;                   // range noise sigma, m
  double max_range = 80;
  double column_deg = 0.4;
  unsigned seed = 7;
};

// Points in the sensor frame (x forward, y left, z up; the sensor at the origin).
inline std::vector<ScanPoint> cast(const Scene& s) {
  const double deg = 3.14159265358979323846 / 180.0;
  const double cp = std::cos(s.pitch_deg * deg), sp = std::sin(s.pitch_deg * deg);
  const double cr = std::cos(s.roll_deg * deg), sr = std::sin(s.roll_deg * deg);
  const double oz = s.terrain(0, 0) + s.mount_height;
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0, s.noise);
  // World-frame hit test along a ray from (0, 0, oz): the nearest obstacle or terrain hit.
  auto inside = [&](double x, double y, double z) -> int {
    for (const Cylinder& c : s.cylinders) {
      const double g = s.terrain(c.x, c.y);
      if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) < c.radius * c.radius && z > g && z < g + c.height) return 2;
    }
    for (const Box& b : s.boxes) {
      const double g = s.terrain(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1));
      if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1 && z < g + b.top) return 2;
    }
    return z < s.terrain(x, y) ? 1 : 0;
  };
  std::vector<ScanPoint> out;
  for (int beam = 0; beam < 16; ++beam) {
    const double e = (-15.0 + 2.0 * beam) * deg;
    for (double a = 0; a < 360.0; a += s.column_deg) {
      // The beam in the sensor frame, then into the world: roll about x, then pitch about y.
      const double dx = std::cos(e) * std::cos(a * deg), dy = std::cos(e) * std::sin(a * deg), dz = std::sin(e);
      const double ry = cr * dy - sr * dz, rz = sr * dy + cr * dz;
      const double wx = cp * dx + sp * rz, wy = ry, wz = -sp * dx + cp * rz;
      double lo = 0, t = 0;
      int hit = 0;
      for (t = 0.05; t < s.max_range; t += 0.05) {
        hit = inside(wx * t, wy * t, oz + wz * t);
        if (hit) break;
        lo = t;
      }
      if (!hit) continue;
      double hi = t;
      for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (inside(wx * mid, wy * mid, oz + wz * mid) ? hi : lo) = mid;
      }
      const double range = hi + noise(rng);
      const double px = wx * hi, py = wy * hi, pz = oz + wz * hi;
      const bool terrain = inside(wx * hi, wy * hi, oz + wz * hi) == 1 && pz - s.terrain(px, py) < 0.02;
      const double r = range;  // back into the sensor frame: along the beam
      out.push_back({float(dx * r), float(dy * r), float(dz * r), terrain, float(pz - s.terrain(px, py))});
    }
  }
  return out;
}

}  // namespace pnlidar::test
