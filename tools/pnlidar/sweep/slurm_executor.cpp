#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cell_record.h"
#include "executors.h"

namespace pnlidar::sweep {

namespace fs = std::filesystem;

namespace {

struct Output {
  int code = -1;
  std::string text;  // stdout and stderr together
};

Output capture(const std::vector<std::string>& argv) {
  Output out;
  FILE* p = ::popen((shell_command(argv) + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.text.append(buf, n);
  const int status = ::pclose(p);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  while (!out.text.empty() && (out.text.back() == '\n' || out.text.back() == ' ')) out.text.pop_back();
  return out;
}

std::string array_script(const std::vector<CellJob>& jobs, const SlurmRun& run, const fs::path& cell_list,
                         const std::string& label) {
  std::string s = "#!/bin/sh\n";
  s += fmt::format("#SBATCH --job-name={}\n", run.job_name);
  s += fmt::format("#SBATCH --array=0-{}{}\n", jobs.size() - 1,
                   run.max_parallel > 0 ? fmt::format("%{}", run.max_parallel) : "");
  s += fmt::format("#SBATCH --cpus-per-task={}\n", run.settings.cpus_per_task);
  s += fmt::format("#SBATCH --output={}\n", (run.work_dir / (label + "-%A_%a.out")).string());
  if (!run.settings.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", run.settings.partition);
  if (!run.settings.time_limit.empty()) s += fmt::format("#SBATCH --time={}\n", run.settings.time_limit);
  for (const auto& flag : run.settings.sbatch) s += fmt::format("#SBATCH {}\n", flag);
  s += "# Task i runs the cell on line i + 1 of the list; the sweep reads its exit_code.\n";
  s += fmt::format("cell=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" {})\n", shell_command({cell_list.string()}));
  s += "sh \"$cell/run.sh\" > \"$cell/log.txt\" 2>&1\n";
  s += "code=$?\n";
  s += "echo \"$code\" > \"$cell/exit_code.tmp\" && mv \"$cell/exit_code.tmp\" \"$cell/exit_code\"\n";
  s += "exit \"$code\"\n";
  return s;
}

std::optional<int> read_exit_code(const fs::path& dir) {
  std::ifstream in(dir / "exit_code");
  int code = 0;
  if (in >> code) return code;
  return std::nullopt;
}

// squeue's view of the array: task index -> state, for the tasks still known to it.
std::map<std::size_t, std::string> queue_states(const std::string& job, bool& job_listed) {
  const Output q = capture({"squeue", "-h", "-r", "-j", job, "-o", "%i %T"});
  std::map<std::size_t, std::string> states;
  job_listed = false;
  if (q.code != 0) return states;  // a finished job may be unknown to squeue: it is gone
  std::istringstream lines(q.text);
  std::string id, state;
  while (lines >> id >> state) {
    job_listed = true;
    const auto us = id.find('_');
    if (us == std::string::npos) continue;
    try {
      states[std::stoul(id.substr(us + 1))] = state;
    } catch (const std::exception&) {
      // a pending range such as 12_[3-7]: not started yet
    }
  }
  return states;
}

// Why a task that left no exit code ended, from the accounting (if the cluster keeps it).
std::string accounting_reason(const std::string& job, std::size_t task) {
  const Output a = capture({"sacct", "-n", "-P", "-X", "-j", fmt::format("{}_{}", job, task), "-o", "State,ExitCode"});
  if (a.code != 0 || a.text.empty())
    return fmt::format("Slurm task {}_{} ended without an exit code (no accounting to ask why)", job, task);
  return fmt::format("Slurm task {}_{} ended without an exit code: {}", job, task, a.text.substr(0, a.text.find('\n')));
}

}  // namespace

std::string run_slurm(const std::vector<CellJob>& jobs, const SlurmRun& run, const ExecutorHooks& hooks) {
  if (jobs.empty()) return {};
  fs::create_directories(run.work_dir);
  std::string stamp = utc_now();  // one array per submission: the files of earlier ones stay
  std::erase_if(stamp, [](char c) { return c == ':' || c == '-'; });
  const std::string label = fmt::format("array-{}-{}", stamp, ::getpid());
  const fs::path cell_list = run.work_dir / (label + ".cells"), script = run.work_dir / (label + ".sh");
  std::string list;
  for (const CellJob& j : jobs) {
    fs::remove(j.dir / "exit_code");  // a stale one would end the new task at once
    list += fs::absolute(j.dir).string() + "\n";
  }
  write_text_atomically(cell_list, list);
  write_text_atomically(script, array_script(jobs, run, cell_list, label));
  const Output sub = capture({"sbatch", "--parsable", script.string()});
  if (sub.code != 0 || sub.text.empty())
    return sub.code == 127 ? "sbatch is not on PATH: is Slurm installed here?"
                           : fmt::format("sbatch could not take the job: {}", sub.text);
  const std::string job = sub.text.substr(0, sub.text.find(';'));
  std::set<std::size_t> pending, started;
  for (std::size_t i = 0; i < jobs.size(); ++i) pending.insert(i);
  bool cancelled = false;
  int gone_polls = 0;
  while (!pending.empty()) {
    const int stop = hooks.stop ? hooks.stop->load() : 0;
    if (stop > 0 && !cancelled) {
      capture({"scancel", job});
      cancelled = true;
    }
    bool listed = false;
    const auto states = queue_states(job, listed);
    for (const auto& [task, state] : states)
      if (task < jobs.size() && state == "RUNNING" && started.insert(task).second)
        hooks.started(task, fmt::format("{}_{}", job, task));
    for (auto it = pending.begin(); it != pending.end();) {
      const std::size_t i = *it;
      if (const auto code = read_exit_code(jobs[i].dir)) {
        // A task short enough to start and end between two polls was never seen running:
        // its record still names its Slurm task.
        if (started.insert(i).second) hooks.started(i, fmt::format("{}_{}", job, i));
        const bool more = hooks.finished(i, CellResult{*code, false, ""});
        it = pending.erase(it);
        if (!more && !cancelled) capture({"scancel", job}), cancelled = true;
      } else {
        ++it;
      }
    }
    // The job has left the queue: what has no exit code by now never will (a time limit,
    // a cancel, a node lost). Two polls of grace for a shared file system to show the files.
    gone_polls = listed ? 0 : gone_polls + 1;
    if (gone_polls > 2) {
      for (std::size_t i : pending)
        hooks.finished(i, CellResult{-1, true, cancelled ? "cancelled by the sweep (interrupted)" : accounting_reason(job, i)});
      pending.clear();
    }
    if (hooks.tick) hooks.tick();
    if (!pending.empty()) std::this_thread::sleep_for(std::chrono::duration<double>(run.poll_seconds));
  }
  return {};
}

}  // namespace pnlidar::sweep
