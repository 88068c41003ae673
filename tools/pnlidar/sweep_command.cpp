// pnlidar sweep: every cell of a sweep file as a normal `pnlidar run`, locally or on Slurm.

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "commands.h"
#include "pnlidar/log.h"
#include "pnlidar/registry.h"
#include "sweep/cell_record.h"
#include "sweep/executors.h"
#include "sweep/metric_check.h"
#include "sweep/sweep_check.h"
#include "sweep/sweep_progress.h"
#include "sweep/sweep_spec.h"

namespace pnlidar::cli {

namespace fs = std::filesystem;
using namespace pnlidar::sweep;

namespace {

std::atomic<int> g_stop{0};

extern "C" void on_sweep_signal(int) { g_stop.fetch_add(1); }

struct Plan {
  SweepSpec spec;
  std::vector<Cell> cells;
  std::vector<CellRecord> records;  // per cell
  std::vector<std::vector<std::string>> argv;
};

fs::path self_path() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("pnlidar") : exe;
}

std::vector<std::string> cell_argv(const CommonOptions& common, const Plan& p, const Cell& c, const fs::path& dir) {
  std::vector<std::string> argv = {self_path().string(), "run", p.spec.pipelines[c.pipeline].path.string(),
                                   "--output", fs::absolute(dir).string(), "--quiet"};
  for (const auto& path : common.plugin_paths) argv.insert(argv.end(), {"--plugin-path", fs::absolute(path).string()});
  for (const Override& o : c.sets) argv.insert(argv.end(), {"--set", o.text});
  if (c.seed) argv.insert(argv.end(), {"--seed", std::to_string(*c.seed)});
  return argv;
}

nlohmann::json axes_of(const SweepSpec& spec, const Cell& c) {
  nlohmann::json a = nlohmann::json::object();
  if (spec.pipelines.size() > 1) a["pipeline"] = spec.pipelines[c.pipeline].name;
  for (const Axis& axis : spec.axes) a[axis.name] = value_name(spec, c, axis.name);
  return a;
}

// Reads, expands and checks the whole sweep; every problem is printed before it gives up.
std::optional<Plan> load_plan(const CommonOptions& common, const SweepOptions& o) {
  Diagnostics d;
  Plan p;
  p.spec = parse_sweep_file(o.file, d);
  if (d.empty()) p.cells = expand_cells(p.spec, d);
  if (d.empty()) {
    StageRegistry registry;
    registry.load_default_plugins();
    for (const auto& path : common.plugin_paths) registry.load_path(path, SourceLocation{"--plugin-path", 0, 0});
    d.merge(registry.load_errors());
    // A warning would repeat once per cell here; each cell's log.txt has it once.
    const LogLevel level = log_level();
    if (level < LogLevel::Error) set_log_level(LogLevel::Error);
    check_cells(p.spec, p.cells, registry, d);
    set_log_level(level);
  }
  if (!d.empty()) {
    std::fprintf(stderr, "%s\n%s: %zu error(s); nothing ran\n", d.str().c_str(), o.file.string().c_str(), d.size());
    return std::nullopt;
  }
  const fs::path cells_dir = o.output / "cells";
  for (const Cell& c : p.cells) {
    p.argv.push_back(cell_argv(common, p, c, cells_dir / c.name));
    CellRecord r;
    r.name = c.name;
    r.axes = axes_of(p.spec, c);
    r.command = shell_command(p.argv.back());
    p.records.push_back(std::move(r));
  }
  return p;
}

nlohmann::json sweep_json(const Plan& p, const SweepOptions& o) {
  nlohmann::json axes = nlohmann::json::array();
  if (p.spec.pipelines.size() > 1) {
    nlohmann::json names = nlohmann::json::array();
    for (const auto& b : p.spec.pipelines) names.push_back(b.name);
    axes.push_back({{"name", "pipeline"}, {"values", names}, {"seeds", false}});
  }
  for (const Axis& a : p.spec.axes) {
    nlohmann::json names = nlohmann::json::array();
    for (const auto& v : a.values) names.push_back(v.name);
    axes.push_back({{"name", a.name}, {"values", names}, {"seeds", a.seeds}});
  }
  nlohmann::json metrics = nlohmann::json::array(), cells = nlohmann::json::array(), pipelines = nlohmann::json::array();
  for (const Metric& m : p.spec.metrics) metrics.push_back(m.path);
  for (const CellRecord& r : p.records) cells.push_back({{"name", r.name}, {"axes", r.axes}});
  for (const auto& b : p.spec.pipelines) pipelines.push_back({{"name", b.name}, {"path", b.path.string()}});
  return {{"schema", kSweepSchema},          {"file", fs::absolute(o.file).string()},
          {"name", p.spec.name.empty() ? o.file.stem().string() : p.spec.name},
          {"description", p.spec.description}, {"pipelines", pipelines},
          {"axes", axes},                      {"metrics", metrics},
          {"cells", cells}};
}

void dry_run(const Plan& p, const SweepOptions& o) {
  std::cout << fmt::format("{}: {} cells (nothing run)\n", o.file.string(), p.cells.size());
  for (std::size_t i = 0; i < p.cells.size(); ++i)
    std::cout << fmt::format("  {}\n    {}\n", p.cells[i].name, p.records[i].command);
}

// The cells that still have to run. A finished cell is never run again; one recorded with
// another command means the sweep file changed under a finished run: that is refused whole.
std::optional<std::vector<std::size_t>> cells_to_run(Plan& p, const SweepOptions& o, std::size_t& finished) {
  std::vector<std::size_t> todo;
  std::vector<std::string> conflicts;
  finished = 0;
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    const fs::path dir = o.output / "cells" / p.cells[i].name;
    const auto old = read_record(dir);
    if (old && old->status == CellStatus::Done && old->exit_code == 0 && run_completed(dir)) {
      if (old->command != p.records[i].command) conflicts.push_back(p.cells[i].name);
      p.records[i] = *old;
      ++finished;
      continue;
    }
    if (old) p.records[i].attempt = old->attempt;
    todo.push_back(i);
  }
  if (!conflicts.empty()) {
    std::fprintf(stderr,
                 "%s: %zu finished cell(s) ran with another command than the sweep file gives now (first: %s, see its "
                 "cell.json); they are kept: sweep into another --output\n",
                 o.output.string().c_str(), conflicts.size(), conflicts.front().c_str());
    return std::nullopt;
  }
  return todo;
}

// A cell that failed or was killed before is moved aside, not overwritten: its log stays.
void set_aside(const fs::path& out, const CellRecord& r) {
  const fs::path dir = out / "cells" / r.name;
  std::error_code ec;
  if (!fs::exists(dir / "log.txt", ec)) return;  // never started: nothing to keep
  const fs::path to = out / "failed" / fmt::format("{}.attempt{}", r.name, std::max(1, r.attempt));
  fs::create_directories(to.parent_path());
  fs::remove_all(to, ec);
  fs::rename(dir, to);
}

double seconds_since(const std::chrono::steady_clock::time_point& t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Session {
  Plan& plan;
  const SweepOptions& o;
  std::vector<std::size_t> todo;
  SweepProgress progress;
  std::vector<std::chrono::steady_clock::time_point> start;
  MetricCheck metrics{plan.spec.metrics, plan.cells};
  std::size_t failed = 0, killed = 0;

  fs::path dir(std::size_t job) const { return o.output / "cells" / plan.cells[todo[job]].name; }

  void on_started(std::size_t job, const std::string& where) {
    CellRecord& r = plan.records[todo[job]];
    r.status = CellStatus::Running;
    r.started = utc_now();
    ++r.attempt;
    r.job = o.executor == "slurm" ? where : "";
    write_record(dir(job), r);
    start[job] = std::chrono::steady_clock::now();
    progress.started();
  }

  bool on_finished(std::size_t job, const CellResult& res) {
    CellRecord& r = plan.records[todo[job]];
    const bool completed = res.exit_code == 0 && !res.killed && run_completed(dir(job));
    r.status = completed ? CellStatus::Done : res.killed ? CellStatus::Killed : CellStatus::Failed;
    r.exit_code = res.exit_code;
    r.reason = completed ? "" : !res.reason.empty() ? res.reason
                             : res.exit_code == 0  ? "the run did not complete (see run.json's outcome)"
                                                   : fmt::format("pnlidar run exited with {}", res.exit_code);
    r.finished = utc_now();
    r.seconds = start[job] == std::chrono::steady_clock::time_point{} ? 0 : seconds_since(start[job]);
    r.log_tail = log_tail(dir(job) / "log.txt");
    write_record(dir(job), r);
    progress.finished(completed, r.seconds);
    if (!completed) {
      res.killed ? ++killed : ++failed;
      if (!res.killed)
        std::fprintf(stderr, "\ncell %s failed (%s); last lines of %s:\n%s\n", r.name.c_str(), r.reason.c_str(),
                     (dir(job) / "log.txt").string().c_str(), fmt::format("{}", fmt::join(r.log_tail, "\n")).c_str());
      return true;
    }
    return metrics.add(plan.cells[todo[job]].pipeline, dir(job), r.name);
  }
};

bool prepare_output(const SweepOptions& o) {
  std::error_code ec;
  const bool exists = fs::exists(o.output / "sweep.json", ec);
  if (exists && !o.resume) {
    std::fprintf(stderr, "%s already holds a sweep: --resume continues it; another --output starts afresh\n",
                 o.output.string().c_str());
    return false;
  }
  if (!exists && o.resume) {
    std::fprintf(stderr, "%s: nothing to resume (no sweep.json)\n", o.output.string().c_str());
    return false;
  }
  fs::create_directories(o.output / "cells", ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create the output folder: %s\n", o.output.string().c_str(), ec.message().c_str());
    return false;
  }
  return true;
}

SlurmRun slurm_run(const Plan& p, const SweepOptions& o) {
  SlurmRun run;
  run.settings = p.spec.slurm;
  if (!o.partition.empty()) run.settings.partition = o.partition;
  if (!o.time_limit.empty()) run.settings.time_limit = o.time_limit;
  if (o.cpus_per_task > 0) run.settings.cpus_per_task = o.cpus_per_task;
  run.settings.sbatch.insert(run.settings.sbatch.end(), o.sbatch.begin(), o.sbatch.end());
  run.max_parallel = o.workers;
  run.work_dir = fs::absolute(o.output / "slurm");
  run.job_name = "pnlidar-" + (p.spec.name.empty() ? o.file.stem().string() : p.spec.name);
  return run;
}

int execute(Plan& plan, const SweepOptions& o, std::vector<std::size_t> todo, std::size_t finished_before) {
  const int workers = o.workers > 0 ? o.workers
                      : plan.spec.workers ? *plan.spec.workers
                                          : int(std::max(1u, std::thread::hardware_concurrency()));
  Session s{plan, o, std::move(todo),
            SweepProgress(plan.spec.name.empty() ? o.file.stem().string() : plan.spec.name, plan.cells.size(),
                     finished_before, workers, !o.quiet),
            {}};
  s.start.resize(s.todo.size());
  // Cells finished before a resume count for the metric check as well.
  std::vector<bool> pending(plan.cells.size(), false);
  for (std::size_t i : s.todo) pending[i] = true;
  for (std::size_t i = 0; i < plan.cells.size(); ++i)
    if (!pending[i] && !s.metrics.add(plan.cells[i].pipeline, o.output / "cells" / plan.cells[i].name, plan.cells[i].name))
      return kExitConfig;
  std::vector<CellJob> jobs;
  for (std::size_t i : s.todo) {
    CellRecord& r = plan.records[i];
    set_aside(o.output, r);
    const fs::path dir = o.output / "cells" / r.name;
    fs::create_directories(dir);
    write_run_script(dir, plan.argv[i], plan.cells[i].env);
    r.status = o.executor == "slurm" ? CellStatus::Queued : CellStatus::Pending;
    r.executor = o.executor;
    write_record(dir, r);
    jobs.push_back({r.name, dir});
  }
  ExecutorHooks hooks;
  hooks.started = [&](std::size_t j, const std::string& w) { s.on_started(j, w); };
  hooks.finished = [&](std::size_t j, const CellResult& r) { return s.on_finished(j, r); };
  hooks.tick = [&] { s.progress.draw(); };
  hooks.stop = &g_stop;
  std::signal(SIGINT, on_sweep_signal);
  std::signal(SIGTERM, on_sweep_signal);
  s.progress.draw(true);
  std::string error;
  if (o.executor == "slurm") error = run_slurm(jobs, slurm_run(plan, o), hooks);
  else run_local(jobs, workers, hooks);
  s.progress.end();
  if (!error.empty()) {
    for (std::size_t i : s.todo) {
      plan.records[i].status = CellStatus::Pending;
      write_record(o.output / "cells" / plan.records[i].name, plan.records[i]);
    }
    std::fprintf(stderr, "pnlidar sweep: %s\nnothing was started; the cells stay as they were\n", error.c_str());
    return kExitRuntime;
  }
  const std::size_t done = std::count_if(plan.records.begin(), plan.records.end(),
                                         [](const CellRecord& r) { return r.status == CellStatus::Done; });
  if (!o.quiet)
    std::fprintf(stderr, "sweep: %zu of %zu cells done, %zu failed, %zu stopped; results in %s\n", done,
                 plan.cells.size(), s.failed, s.killed, o.output.string().c_str());
  if (!s.metrics.ok()) return kExitConfig;
  return done == plan.cells.size() ? kExitOk : kExitRuntime;
}

}  // namespace

int run_sweep(const CommonOptions& common, const SweepOptions& o) {
  std::optional<Plan> plan = load_plan(common, o);
  if (!plan) return kExitConfig;
  if (o.dry_run) {
    dry_run(*plan, o);
    return kExitOk;
  }
  if (o.executor != "local" && o.executor != "slurm") {
    std::fprintf(stderr, "--executor %s: use local or slurm\n", o.executor.c_str());
    return kExitConfig;
  }
  if (!prepare_output(o)) return kExitConfig;
  std::size_t finished = 0;
  const auto todo = cells_to_run(*plan, o, finished);
  if (!todo) return kExitConfig;
  write_text_atomically(o.output / "sweep.json", sweep_json(*plan, o).dump(2) + "\n");
  if (todo->empty()) {
    if (!o.quiet) std::fprintf(stderr, "sweep: all %zu cells are done already\n", plan->cells.size());
    return kExitOk;
  }
  return execute(*plan, o, *todo, finished);
}

}  // namespace pnlidar::cli
