#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "pnlidar/clustering/bev_grid.h"

namespace pnlidar::refine {
namespace {

struct Points {
  std::vector<float> xyz;
  void add(float x, float y, float z) { xyz.insert(xyz.end(), {x, y, z}); }
  clustering::CloudView view() const { return {xyz.data(), xyz.size() / 3, 3}; }
  std::vector<std::uint32_t> all() const {
    std::vector<std::uint32_t> m(xyz.size() / 3);
    std::iota(m.begin(), m.end(), 0u);
    return m;
  }
  Box box() const {
    Box b{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
    for (std::size_t i = 0; i < xyz.size(); i += 3) b.add(xyz[i], xyz[i + 1], xyz[i + 2]);
    return b;
  }
};

// Cell sizes and positions below are binary fractions, so that a coordinate divided by the
// cell and multiplied by its inverse fall in the same cell.

// What the grid must hold, computed the plain way: per (column, row), in order of first
// arrival, the point count and highest z; and every member's cell.
struct Expected {
  std::vector<std::pair<int, int>> cells;
  std::vector<std::uint32_t> count;
  std::vector<float> zmax;
  std::vector<std::uint32_t> cell_of;
};
Expected expected(const Points& p, float cell) {
  Expected e;
  std::map<std::pair<int, int>, std::uint32_t> id;
  const Box b = p.box();
  for (std::size_t i = 0; i < p.xyz.size() / 3; ++i) {
    const std::pair<int, int> key{int((p.xyz[3 * i] - b.lo[0]) / cell), int((p.xyz[3 * i + 1] - b.lo[1]) / cell)};
    auto [it, fresh] = id.emplace(key, std::uint32_t(e.cells.size()));
    if (fresh) e.cells.push_back(key), e.count.push_back(0), e.zmax.push_back(p.xyz[3 * i + 2]);
    ++e.count[it->second];
    e.zmax[it->second] = std::max(e.zmax[it->second], p.xyz[3 * i + 2]);
    e.cell_of.push_back(it->second);
  }
  return e;
}

void expect_grid(const BevGrid& g, const Expected& e) {
  ASSERT_EQ(g.cells(), e.cells.size());
  for (std::size_t c = 0; c < g.cells(); ++c) {
    EXPECT_EQ(g.column(c), e.cells[c].first) << "cell " << c;
    EXPECT_EQ(g.row(c), e.cells[c].second) << "cell " << c;
    EXPECT_EQ(g.count(c), e.count[c]) << "cell " << c;
    EXPECT_EQ(g.zmax(c), e.zmax[c]) << "cell " << c;
    EXPECT_EQ(g.lookup(g.column(c), g.row(c)), std::int32_t(c));
  }
  for (std::size_t k = 0; k < e.cell_of.size(); ++k) EXPECT_EQ(g.cell_of(k), e.cell_of[k]) << "member " << k;
}

TEST(BevGrid, EveryPointInACellOfItsOwn) {
  Points p;
  for (int i = 0; i < 50; ++i) p.add(0.125f * float(i) + 0.0625f, 0.0625f, float(i % 7));
  BevGrid g;
  g.build(p.view(), p.all(), 0.125f, p.box());
  expect_grid(g, expected(p, 0.125f));
  EXPECT_EQ(g.cells(), 50u);
}

TEST(BevGrid, AllPointsInOneCell) {
  Points p;
  for (int i = 0; i < 20; ++i) p.add(0.001f * float(i), 0.002f * float(i), 1.0f - 0.01f * float(i));
  BevGrid g;
  g.build(p.view(), p.all(), 0.5f, p.box());
  expect_grid(g, expected(p, 0.5f));
  ASSERT_EQ(g.cells(), 1u);
  EXPECT_EQ(g.count(0), 20u);
  EXPECT_EQ(g.zmax(0), 1.0f);
}

TEST(BevGrid, ReturningCellsAndNeighbours) {
  Points p;  // a ring that comes back to cells it opened, in a 3 x 3 block with a hole
  const int order[][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {0, 0}, {2, 2}, {1, 0}};
  float z = 0;
  for (const auto& o : order) p.add(0.25f * float(o[0]) + 0.125f, 0.25f * float(o[1]) + 0.125f, z += 0.1f);
  BevGrid g;
  g.build(p.view(), p.all(), 0.25f, p.box());
  expect_grid(g, expected(p, 0.25f));
  EXPECT_EQ(g.lookup(1, 1), BevGrid::kNone);  // the hole
  EXPECT_EQ(g.adjacent(std::size_t(g.lookup(0, 0))).size(), 2u);
  EXPECT_EQ(g.adjacent(std::size_t(g.lookup(1, 0))).size(), 4u);
}

// The buffers are kept between builds: a small grid after a large one holds only its own cells.
TEST(BevGrid, ASmallBuildAfterALargeOneKeepsNothingOfIt) {
  Points large, small;
  for (int i = 0; i < 400; ++i) large.add(0.125f * float(i % 20), 0.125f * float(i / 20), 1.0f);
  small.add(0.0625f, 0.0625f, 2.0f), small.add(0.3125f, 0.0625f, 3.0f);
  BevGrid g;
  g.build(large.view(), large.all(), 0.125f, large.box());
  g.build(small.view(), small.all(), 0.125f, small.box());
  expect_grid(g, expected(small, 0.125f));
  for (int c = 0; c < 20; ++c)
    for (int r = 0; r < 20; ++r)
      if (!(r == 0 && (c == 0 || c == 2))) EXPECT_EQ(g.lookup(c, r), BevGrid::kNone) << c << ", " << r;
}

// A box too large for the dense index (two returns hundreds of metres apart) goes to the hash
// table, which must give the same cells and ids as the dense index would.
TEST(BevGrid, HashedModeGivesTheSameCells) {
  Points p;
  for (int i = 0; i < 30; ++i) p.add(0.03125f * float(i), 0.0f, float(i));
  p.add(400.0f, 400.0f, -1.0f);
  for (int i = 0; i < 30; ++i) p.add(0.03125f * float(i), 0.09375f, float(-i));
  BevGrid g;
  g.build(p.view(), p.all(), 0.0625f, p.box());
  expect_grid(g, expected(p, 0.0625f));
}

}  // namespace
}  // namespace pnlidar::refine
