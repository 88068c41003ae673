// filters.ground_patch on one core, next to the other ground stages: simulated VLP-16 scans of
// the stationary atrium (frames 0, 100, ..., 2400, 28.6k points) and the same hall seen by an
// HDL-64E (10 frames 250 apart, 131k points). "Core/" calls pnlidar::seg::PatchGround alone;
// "Stage/" runs the plugins through StageHarness (both output clouds, framework overhead).
//
// Each iteration processes one scan; the scans cycle. Reported over the iterations: median
// and 95th percentile wall time (median_ms, p95_ms) and the thread's median CPU time
// (cpu_median_ms: what counts on a shared machine).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pnlidar/filters/patch_ground.h"
#include "atrium_scans.h"
#include "bench_timing.h"
#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace {

using pnlidar::bench::timed;

using pnlidar::Point;
using pnlidar::PointCloud;
using pnlidar::testing::StageHarness;
using Clock = std::chrono::steady_clock;

const std::vector<std::shared_ptr<PointCloud>>& scans(const std::string& sensor) { return pnlidar::bench::atrium_scans(sensor); }


void Core_GroundPatch(benchmark::State& state, const std::string& sensor) {
  const auto& clouds = scans(sensor);
  pnlidar::seg::PatchGround ground;
  timed(state, clouds, [&](std::size_t k) {
    ground.classify(std::span<const Point>(clouds[k]->points));
    benchmark::DoNotOptimize(ground.ground_count());
  });
}

void Stage(benchmark::State& state, const std::string& sensor, const char* type) {
  const auto& clouds = scans(sensor);
  StageHarness h(std::string("type: ") + type);
  timed(state, clouds, [&](std::size_t k) {
    h.push("cloud", clouds[k]);
    h.run();
    benchmark::DoNotOptimize(h.output<PointCloud>("cloud")->points.size());
  });
}

}  // namespace

BENCHMARK_CAPTURE(Core_GroundPatch, vlp16, std::string("vlp16"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Core_GroundPatch, hdl64e, std::string("hdl64e"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Stage, GroundPatch_vlp16, std::string("vlp16"), "filters.ground_patch")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Stage, GroundPatch_hdl64e, std::string("hdl64e"), "filters.ground_patch")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Stage, GroundGpf_vlp16, std::string("vlp16"), "filters.ground_gpf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Stage, GroundZ_vlp16, std::string("vlp16"), "filters.ground_z")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Stage, GroundAngle_vlp16, std::string("vlp16"), "filters.ground_angle")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
