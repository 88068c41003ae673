// Frames per second of the simulator on one core: atrium_stationary with a VLP-16 (the
// paper's sensor) and, for reference, the same hall with an HDL-64E and with the robot moving.
#include <benchmark/benchmark.h>

#include <string>

#include "pnlidar/sim/simulator.hpp"

namespace {

using pnlidar::sim::Frame;
using pnlidar::sim::Scenario;
using pnlidar::sim::Simulator;

Scenario atrium(const char* file, const char* sensor) {
  Scenario scenario = pnlidar::sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/" + file);
  const pnlidar::sim::SensorModel model = pnlidar::sim::sensor_by_name(sensor);
  scenario.sensor = model;
  return scenario;
}

// Renders consecutive frames, as a pipeline would, cycling through the first 3000 (5 min).
void render_frames(benchmark::State& state, const char* file, const char* sensor) {
  Simulator simulator(atrium(file, sensor), 1);
  Frame frame;
  std::size_t index = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    simulator.render(index, frame);
    points += frame.points.size();
    benchmark::DoNotOptimize(frame.points.data());
    index = (index + 1) % 3000;
  }
  state.counters["points/frame"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

void BM_AtriumStationaryVlp16(benchmark::State& state) {
  render_frames(state, "atrium_stationary.yaml", "vlp16");
}
void BM_AtriumMovingVlp16(benchmark::State& state) {
  render_frames(state, "atrium_moving.yaml", "vlp16");
}
void BM_AtriumStationaryHdl64e(benchmark::State& state) {
  render_frames(state, "atrium_stationary.yaml", "hdl64e");
}
void BM_AtriumStationaryOs1_128(benchmark::State& state) {
  render_frames(state, "atrium_stationary.yaml", "os1-128");
}

BENCHMARK(BM_AtriumStationaryVlp16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AtriumMovingVlp16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AtriumStationaryHdl64e)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AtriumStationaryOs1_128)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
