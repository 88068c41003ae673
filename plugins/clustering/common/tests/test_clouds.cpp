#include "test_clouds.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace pnlidar::clustering::test {

namespace {

struct Dsu {
  std::vector<std::uint32_t> p;
  explicit Dsu(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (p[a] != a) a = p[a] = p[p[a]];
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

bool linked(const CloudView& c, std::size_t i, std::size_t j, float thr) {
  return squared_distance(c.x(i), c.y(i), c.z(i), c.x(j), c.y(j), c.z(j)) < thr;
}

Clusters from_components(const std::vector<std::uint32_t>& comp, std::size_t bound, const SizeLimits& limits) {
  ComponentAssembler a;
  Clusters out;
  a.assemble(comp, bound, limits, out);
  return out;
}

}  // namespace

Clusters brute_force(const CloudView& cloud, double tolerance, const SizeLimits& limits) {
  const float thr = squared_threshold(tolerance);
  Dsu dsu(cloud.size);
  for (std::size_t i = 0; i < cloud.size; ++i)
    for (std::size_t j = i + 1; j < cloud.size; ++j)
      if (linked(cloud, i, j, thr)) dsu.unite(std::uint32_t(i), std::uint32_t(j));
  std::vector<std::uint32_t> comp(cloud.size);
  for (std::size_t i = 0; i < cloud.size; ++i) comp[i] = dsu.find(std::uint32_t(i));
  return from_components(comp, cloud.size, limits);
}

Clusters brute_force_adaptive(const CloudView& cloud, const AdaptiveConfig& config) {
  const RingLayout& rings = config.rings;
  std::vector<int> ring(cloud.size);
  for (std::size_t i = 0; i < cloud.size; ++i) ring[i] = rings.ring_of(squared_range(cloud, i, config.range_mode));
  Dsu dsu(cloud.size);
  for (std::size_t i = 0; i < cloud.size; ++i) {
    if (ring[i] < 0) continue;
    for (std::size_t j = i + 1; j < cloud.size; ++j) {
      if (ring[j] < 0) continue;
      if (ring[i] != ring[j] && !config.merge_ring_borders) continue;
      const int inner = std::min(ring[i], ring[j]);
      if (linked(cloud, i, j, squared_threshold(rings.tolerance(std::size_t(inner)))))
        dsu.unite(std::uint32_t(i), std::uint32_t(j));
    }
  }
  std::vector<std::uint32_t> comp(cloud.size, ComponentAssembler::kNone);
  for (std::size_t i = 0; i < cloud.size; ++i)
    if (ring[i] >= 0) comp[i] = dsu.find(std::uint32_t(i));
  return from_components(comp, cloud.size, config.limits);
}

std::string describe_difference(const Clusters& expected, const Clusters& actual) {
  if (expected == actual) return {};
  std::ostringstream s;
  s << "expected " << expected.size() << " clusters (" << expected.indices.size() << " points), got "
    << actual.size() << " (" << actual.indices.size() << " points)";
  const std::size_t n = std::min(expected.size(), actual.size());
  for (std::size_t k = 0; k < n; ++k) {
    const auto a = expected.members(k), b = actual.members(k);
    if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) {
      s << "; first difference at cluster " << k << ": expected " << a.size() << " points from " << a.front()
        << ", got " << b.size() << " points from " << b.front();
      break;
    }
  }
  return s.str();
}

std::vector<Xyz> random_cloud(std::mt19937& rng, std::size_t uniform, std::size_t clumps, float box, float lattice) {
  std::uniform_real_distribution<float> u(-box, box);
  std::normal_distribution<float> g(0.0f, 0.15f);
  std::vector<Xyz> pts;
  for (std::size_t i = 0; i < uniform; ++i) pts.push_back({u(rng), u(rng), u(rng)});
  for (std::size_t c = 0; c < clumps; ++c) {
    const Xyz centre{u(rng), u(rng), u(rng)};
    for (int i = 0; i < 40; ++i) pts.push_back({centre.x + g(rng), centre.y + g(rng), centre.z + g(rng)});
  }
  if (lattice > 0) {
    // A small lattice: neighbours exactly `lattice` apart along the axes, sqrt(2)·lattice on
    // face diagonals; placed at a float-exact offset.
    const float ox = std::round(u(rng)), oy = std::round(u(rng));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) pts.push_back({ox + float(i) * lattice, oy + float(j) * lattice, float(k) * lattice});
  }
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

void add_person(std::vector<Xyz>& pts, float cx, float cy, float radius, float z0, float height, float step) {
  const int around = std::max(6, int(2.0f * 3.14159265f * radius / step));
  for (float z = z0; z <= z0 + height; z += step)
    for (int a = 0; a < around; ++a) {
      const float t = 2.0f * 3.14159265f * float(a) / float(around);
      pts.push_back({cx + radius * std::cos(t), cy + radius * std::sin(t), z});
    }
}

}  // namespace pnlidar::clustering::test
