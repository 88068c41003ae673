// Rendering into a reused Frame must not allocate once its buffers have grown: the
// simulator runs inside a real-time pipeline.
#include <gtest/gtest.h>


#include "test_support.hpp"
#include "pnlidar/testing/allocation_counter.h"


namespace pnlidar::sim {
namespace {

TEST(Allocation, RenderingAStationaryAtriumAllocatesNothingAfterTheFirstFrame) {
  Simulator simulator(testing::load_named("atrium_stationary.yaml"), 1);
  Frame frame;
  simulator.render(0, frame);
  const std::size_t before = pnlidar::testing::heap_allocations.load();
  for (std::size_t k : {1u, 2u, 700u, 3000u, 11999u}) simulator.render(k, frame);
  EXPECT_EQ(pnlidar::testing::heap_allocations.load() - before, 0u);
}

}  // namespace
}  // namespace pnlidar::sim
