#pragma once

// What the benchmarks share: this thread's CPU time (on a shared machine it leaves out the
// time the thread waited), percentiles of per-scan times, and the loop that times a stage
// scan by scan. Header-only; bench/CMakeLists.txt makes it pnlidar::bench_timing.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <vector>

#include "pnlidar/types/point_cloud.h"

namespace pnlidar::bench {

inline double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// The q-quantile (0.5: the median) of `v`, which it sorts.
inline double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

// Times `process(k)` for scan k of `clouds`, cycling: wall clock and this thread's CPU time
// (the same on a quiet core; CPU time is what counts when the machine is shared). Counters:
// wall-clock median and 95th percentile, CPU median, points per scan, ns per point.
template <class F>
void timed(benchmark::State& state, const std::vector<std::shared_ptr<PointCloud>>& clouds, F&& process) {
  std::vector<double> wall, cpu;
  wall.reserve(1 << 16);
  cpu.reserve(1 << 16);
  double points = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % clouds.size();
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    process(k);
    const double c1 = thread_cpu_ms();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    cpu.push_back(c1 - c0);
    points += double(clouds[k]->points.size());
  }
  if (wall.empty()) return;
  state.counters["median_ms"] = percentile(wall, 0.5);
  state.counters["p95_ms"] = percentile(wall, 0.95);
  state.counters["cpu_median_ms"] = percentile(cpu, 0.5);
  state.counters["points"] = points / double(wall.size());
  state.counters["ns_per_point"] = 1e6 * percentile(cpu, 0.5) / (points / double(wall.size()));
}

}  // namespace pnlidar::bench
