// Decode speed of the core: packets through the frame assembler (decode, xyz, frame cut).
//   build/bin/velodyne_bench

#include <benchmark/benchmark.h>

#include "pnlidar/velodyne/frame_assembler.hpp"
#include "synthetic_packets.hpp"

namespace {

using namespace pnlidar::velodyne;

void decode(benchmark::State& state, Model model, ReturnMode mode) {
  testing::SpinningSensor s;
  s.model = model;
  s.mode = mode;
  s.rpm = 600;
  s.distance = [](int firing, int channel) { return std::uint16_t(1000 + (firing * 7 + channel * 13) % 20000); };
  const auto packets = s.packets(2000);
  FrameAssembler a(PacketDecoder(builtin_calibration(model), {}), 0.0);
  Frame f;
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    a.add(PacketView(packets[i % packets.size()]), double(i) * 1e-3, i);
    ++i;
    while (a.take(f)) points += f.points.size();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));  // packets
  benchmark::DoNotOptimize(points);
}

void BM_Vlp16Strongest(benchmark::State& s) { decode(s, Model::Vlp16, ReturnMode::Strongest); }
void BM_Vlp16Dual(benchmark::State& s) { decode(s, Model::Vlp16, ReturnMode::Dual); }
void BM_Vlp32cStrongest(benchmark::State& s) { decode(s, Model::Vlp32c, ReturnMode::Strongest); }
BENCHMARK(BM_Vlp16Strongest);
BENCHMARK(BM_Vlp16Dual);
BENCHMARK(BM_Vlp32cStrongest);

}  // namespace

BENCHMARK_MAIN();
