// Rendering into a reused Frame must not allocate once its buffers have grown: the
// simulator runs inside a real-time pipeline.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_support.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace pnlidar::sim {
namespace {

TEST(Allocation, RenderingAStationaryAtriumAllocatesNothingAfterTheFirstFrame) {
  Simulator simulator(testing::load_named("atrium_stationary.yaml"), 1);
  Frame frame;
  simulator.render(0, frame);
  const std::size_t before = g_allocations.load();
  for (std::size_t k : {1u, 2u, 700u, 3000u, 11999u}) simulator.render(k, frame);
  EXPECT_EQ(g_allocations.load() - before, 0u);
}

}  // namespace
}  // namespace pnlidar::sim
