// Ground classification quality of the four ground stages against the simulator's per-point
// truth (PointClass::floor), as a Markdown table: precision and recall of the removed points
// as floor, and the share of pedestrian points kept. Scenes: the shipped scenarios, with the
// sensor mount height changed, and with every scan rotated to emulate a pitched / rolled
// sensor (the simulator's floor is flat and its sensor level). Each stage runs with its
// shipped defaults (ground_z at z_min -0.8 as in the paper), told nothing about the change.
//
// Run: build/bin/ground_quality [frames per scene, default 40]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "pnlidar/sim/simulator.hpp"
#include "pnlidar/testing/stage_harness.h"
#include "pnlidar/types/point_cloud.h"

namespace {

using pnlidar::Point;
using pnlidar::PointCloud;
using pnlidar::testing::StageHarness;
namespace sim = pnlidar::sim;

struct Config {
  std::string scenario;
  double mount_height;
  double pitch_deg, roll_deg;
};

struct Counts {
  double floor = 0, removed = 0, floor_removed = 0, pedestrian = 0, pedestrian_kept = 0;
  double precision() const { return 100.0 * floor_removed / std::max(removed, 1.0); }
  double recall() const { return 100.0 * floor_removed / std::max(floor, 1.0); }
  double kept() const { return 100.0 * pedestrian_kept / std::max(pedestrian, 1.0); }
};

const char* const kStages[] = {"filters.ground_patch", "filters.ground_z", "filters.ground_gpf", "filters.ground_angle"};

// Rotates every point: roll about x, then pitch about y (what a tilted mount does to the scan).
void tilt(PointCloud& cloud, double pitch_deg, double roll_deg) {
  const double d = 3.14159265358979323846 / 180;
  const double cp = std::cos(pitch_deg * d), sp = std::sin(pitch_deg * d), cr = std::cos(roll_deg * d),
               sr = std::sin(roll_deg * d);
  for (Point& p : cloud.points) {
    const double y = cr * p.y - sr * p.z, z1 = sr * p.y + cr * p.z;
    const double x = cp * p.x + sp * z1, z = -sp * p.x + cp * z1;
    p.x = float(x), p.y = float(y), p.z = float(z);
  }
}

void score(const sim::Frame& frame, const PointCloud& out, std::vector<std::uint8_t>& kept, Counts& c) {
  kept.assign(frame.points.size(), 0);
  for (std::size_t i = 0; i < out.points.size(); ++i) kept[out.original_index(i)] = 1;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const auto cls = sim::PointClass(frame.point_class[i]);
    const bool removed = !kept[i];
    c.removed += removed;
    if (cls == sim::PointClass::floor) c.floor += 1, c.floor_removed += removed;
    if (cls == sim::PointClass::pedestrian) c.pedestrian += 1, c.pedestrian_kept += !removed;
  }
}

void run(const Config& config, std::size_t frames) {
  sim::Scenario scenario = sim::load_scenario(std::string(PNLIDAR_SIM_SCENARIO_DIR) + "/" + config.scenario + ".yaml");
  scenario.mount_height = config.mount_height;
  sim::Simulator simulator(std::move(scenario), 1);
  std::vector<std::unique_ptr<StageHarness>> stages;
  for (const char* type : kStages) stages.push_back(std::make_unique<StageHarness>(std::string("type: ") + type));
  std::vector<Counts> counts(stages.size());
  const std::size_t step = std::max<std::size_t>(1, simulator.frame_count() / frames);
  sim::Frame frame;
  std::vector<std::uint8_t> kept;
  for (std::size_t k = 0; k < simulator.frame_count(); k += step) {
    simulator.render(k, frame);
    auto cloud = std::make_shared<PointCloud>();
    cloud->header.sequence = frame.sequence;
    cloud->header.sensor = "vlp16";
    cloud->points.resize(frame.points.size());
    std::memcpy(cloud->points.data(), frame.points.data(), frame.points.size() * sizeof(Point));
    if (config.pitch_deg != 0 || config.roll_deg != 0) tilt(*cloud, config.pitch_deg, config.roll_deg);
    for (std::size_t s = 0; s < stages.size(); ++s) {
      stages[s]->push("cloud", cloud);
      stages[s]->run();
      score(frame, *stages[s]->output<PointCloud>("cloud"), kept, counts[s]);
    }
  }
  std::printf("| %s | %.1f m | %+.0f° / %+.0f° |", config.scenario.c_str(), config.mount_height, config.pitch_deg,
              config.roll_deg);
  for (const Counts& c : counts) std::printf(" %.1f / %.1f / %.1f |", c.precision(), c.recall(), c.kept());
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t frames = argc > 1 ? std::size_t(std::atol(argv[1])) : 40;
  std::printf("| scene | mount | pitch / roll |");
  for (const char* type : kStages) std::printf(" %s P / R / ped. kept %% |", type);
  std::printf("\n|---|---|---|---|---|---|---|\n");
  for (const char* scenario : {"two_people_crossing", "atrium_stationary", "atrium_moving"}) {
    for (double h : {0.8, 0.5, 1.5, 2.0}) run({scenario, h, 0, 0}, frames);
    run({scenario, 0.8, 5, 0}, frames);
    run({scenario, 0.8, 10, 0}, frames);
    run({scenario, 0.8, -10, 0}, frames);
    run({scenario, 0.8, 5, 10}, frames);
  }
  return 0;
}
