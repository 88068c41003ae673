#pragma once

// Where a sweep's cells run. Each cell is its run.sh, with its output in log.txt; the
// executors only start them, watch them and report how each ended. The records are the
// caller's (cell_record.h).

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace pnlidar::sweep {

struct CellJob {
  std::string name;
  std::filesystem::path dir;  // holds run.sh; log.txt is written there
};

struct CellResult {
  int exit_code = -1;
  bool killed = false;  // stopped by the sweep (Ctrl-C, scancel) or by a signal
  std::string reason;   // empty when it exited on its own
};

struct ExecutorHooks {
  std::function<void(std::size_t job, const std::string& where)> started;  // where: "pid N", or the Slurm task (job_index)
  // Returns false to start no more cells (those running are let finish).
  std::function<bool(std::size_t job, const CellResult&)> finished;
  std::function<void()> tick;  // called about once a second, for the progress line
  // 1: stop (running cells get SIGTERM and write what they have); 2: kill them now.
  const std::atomic<int>* stop = nullptr;
};

// Runs up to `workers` cells at once as child processes.
void run_local(const std::vector<CellJob>& jobs, int workers, const ExecutorHooks& hooks);

struct SlurmRun {
  SlurmSettings settings;
  int max_parallel = 0;              // the array's %N; 0: as many as Slurm gives
  std::filesystem::path work_dir;    // <output>/slurm: the array script, the cell list, Slurm's own logs
  std::string job_name;
  double poll_seconds = 1.0;
};

// Submits the cells as one job array and waits for it. Returns an empty string, or why Slurm
// could not take the job (nothing was started then).
std::string run_slurm(const std::vector<CellJob>& jobs, const SlurmRun& run, const ExecutorHooks& hooks);

}  // namespace pnlidar::sweep
