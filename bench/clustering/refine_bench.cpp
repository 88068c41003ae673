// clustering.refine's cost on one core, next to the adaptive clusterer's own on the same
// scans: 20 simulated VLP-16 scans of atrium_stationary spread over its first 2,500 frames,
// ground cut at z > -0.8 m (the paper's threshold, which leaves half of the floor), adaptive
// clustering (the fast core), then the refinement with its defaults and with each rule off.
// Every iteration refines the next scan, timed in thread CPU time; the counters give the
// median ms per scan. The scans rotate, so each is refined with its cloud out of the core's
// caches. The `pipeline_order` benchmark runs as a pipeline does instead: each scan is
// clustered, then refined at once, both timed in the same iteration, so that the two medians
// come from the same minutes of this machine. Each benchmark also prints a digest of its refined clusters over the 20
// scans to stderr: a change meant only to make the refinement faster must leave it unchanged.
//
//   taskset -c 1 build/bin/refine_bench

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <set>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "pnlidar/clustering/cluster_refiner.h"
#include "pnlidar/clustering/clusterers.h"
#include "pnlidar/sim/simulator.hpp"

namespace {

namespace cl = pnlidar::clustering;

struct Scan {
  std::vector<float> xyz;
  cl::Clusters clusters;
  double adaptive_ms = 0;
  cl::CloudView view() const { return {xyz.data(), xyz.size() / 3, 3}; }
};

using pnlidar::bench::thread_cpu_ms;
double median(std::vector<double> v) { return pnlidar::bench::percentile(v, 0.5); }

cl::AdaptiveConfig adaptive_config() {
  cl::AdaptiveConfig config;
  config.rings = cl::RingLayout(2.0, 0.1, 40.0);
  config.limits = {5, 30000};
  return config;
}

const std::vector<Scan>& scans() {
  static std::vector<Scan> set = [] {
    pnlidar::sim::Simulator simulator(
        pnlidar::sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/atrium_stationary.yaml"), 42);
    const cl::AdaptiveConfig config = adaptive_config();
    cl::FastAdaptive adaptive;
    pnlidar::sim::Frame frame;
    std::vector<Scan> out;
    for (std::size_t k = 0; k < 20; ++k) {
      simulator.render(k * 125, frame);
      Scan s;
      for (const auto& p : frame.points)
        if (p.z >= -0.8f) s.xyz.insert(s.xyz.end(), {p.x, p.y, p.z});
      std::vector<double> ms;
      for (int r = 0; r < 5; ++r) {  // the clusterer's median over 5 runs, warm
        const double t0 = thread_cpu_ms();
        adaptive.cluster(s.view(), config, s.clusters);
        ms.push_back(thread_cpu_ms() - t0);
      }
      s.adaptive_ms = median(ms);
      out.push_back(std::move(s));
    }
    return out;
  }();
  return set;
}

// FNV-1a over every scan's member indices and cluster ends, in order.
struct Digest {
  std::uint64_t value = 14695981039346656037ull;
  void add(std::uint32_t v) {
    for (int b = 0; b < 4; ++b) value = (value ^ ((v >> (8 * b)) & 0xffu)) * 1099511628211ull;
  }
  void add(const cl::Clusters& c) {
    for (std::uint32_t i : c.indices) add(i);
    for (std::uint32_t o : c.offsets) add(o);
  }
};

// Refines every scan once (which also grows the refiner's buffers) and prints the digest.
void print_digest(const char* name, pnlidar::refine::ClusterRefiner& refiner) {
  cl::Clusters out;
  Digest digest;
  for (const Scan& s : scans()) {
    refiner.refine(s.view(), s.clusters, out);
    digest.add(out);
  }
  static std::set<std::string> printed;  // the library calls a benchmark more than once
  if (printed.insert(name).second)
    std::fprintf(stderr, "refine/%s: output digest %016llx\n", name, (unsigned long long)digest.value);
}

void refine(benchmark::State& state, const char* name, pnlidar::refine::RefineConfig config) {
  const auto& set = scans();
  pnlidar::refine::ClusterRefiner refiner(config);
  print_digest(name, refiner);
  cl::Clusters out;
  std::vector<double> ms, adaptive;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = set[k++ % set.size()];
    const double t0 = thread_cpu_ms();
    refiner.refine(s.view(), s.clusters, out);
    ms.push_back(thread_cpu_ms() - t0);
    adaptive.push_back(s.adaptive_ms);
    benchmark::DoNotOptimize(out.indices.data());
  }
  double points = 0;
  for (const Scan& s : set) points += double(s.xyz.size() / 3);
  state.counters["points"] = points / double(set.size());
  state.counters["refine_median_ms"] = median(ms);
  state.counters["adaptive_median_ms"] = median(adaptive);
  state.counters["refine_share_of_adaptive"] = median(ms) / median(adaptive);
}

void refine_in_pipeline_order(benchmark::State& state) {
  const auto& set = scans();
  pnlidar::refine::ClusterRefiner refiner;
  print_digest("pipeline_order", refiner);
  const cl::AdaptiveConfig config = adaptive_config();
  cl::FastAdaptive adaptive;
  cl::Clusters clusters, out;
  std::vector<double> refine_ms, adaptive_ms;
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan& s = set[k++ % set.size()];
    const double t0 = thread_cpu_ms();
    adaptive.cluster(s.view(), config, clusters);
    const double t1 = thread_cpu_ms();
    refiner.refine(s.view(), clusters, out);
    refine_ms.push_back(thread_cpu_ms() - t1);
    adaptive_ms.push_back(t1 - t0);
    benchmark::DoNotOptimize(out.indices.data());
  }
  state.counters["refine_median_ms"] = median(refine_ms);
  state.counters["adaptive_median_ms"] = median(adaptive_ms);
  state.counters["refine_share_of_adaptive"] = median(refine_ms) / median(adaptive_ms);
}

pnlidar::refine::RefineConfig with(void (*change)(pnlidar::refine::RefineConfig&)) {
  pnlidar::refine::RefineConfig c;
  change(c);
  return c;
}

BENCHMARK_CAPTURE(refine, defaults, "defaults", pnlidar::refine::RefineConfig{});
BENCHMARK(refine_in_pipeline_order)->Name("refine/pipeline_order");
BENCHMARK_CAPTURE(refine, no_residue, "no_residue", with([](auto& c) { c.ground_residue = pnlidar::refine::ResidueMode::kOff; }));
BENCHMARK_CAPTURE(refine, no_split, "no_split", with([](auto& c) { c.split = false; }));
BENCHMARK_CAPTURE(refine, no_join, "no_join", with([](auto& c) { c.join = false; }));

}  // namespace

BENCHMARK_MAIN();
