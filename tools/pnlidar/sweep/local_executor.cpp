#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

#include <fmt/format.h>

#include "executors.h"

namespace pnlidar::sweep {

namespace {

struct Running {
  pid_t pid;
  std::size_t job;
};

// /bin/sh run.sh > log.txt 2>&1, in its own process group so that a stop reaches the whole
// cell, and told to stop (SIGTERM: it writes what it has) should the sweep itself die.
pid_t spawn_cell(const CellJob& job, std::string& error) {
  const std::string log = (job.dir / "log.txt").string(), script = (job.dir / "run.sh").string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = fmt::format("cannot start /bin/sh {}: {}", script, std::strerror(errno));
    return -1;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(125);  // the sweep died before the line above
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1), ::dup2(fd, 2), ::close(fd);
    ::signal(SIGINT, SIG_DFL), ::signal(SIGTERM, SIG_DFL);
    ::execl("/bin/sh", "sh", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from here, so that a stop right after the fork finds the group
  return pid;
}

CellResult result_of(int status, int stop_level) {
  CellResult r;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.exit_code = 128 + WTERMSIG(status);
    r.killed = true;
    r.reason = fmt::format("ended by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  }
  if (stop_level > 0) {
    r.killed = true;
    if (r.reason.empty()) r.reason = "stopped by the sweep (interrupted)";
  }
  return r;
}

}  // namespace

void run_local(const std::vector<CellJob>& jobs, int workers, const ExecutorHooks& hooks) {
  std::vector<Running> running;
  std::size_t next = 0;
  bool accepting = true;
  int signalled = 0;  // the stop level already passed on to the cells
  auto last_tick = std::chrono::steady_clock::now();
  while (true) {
    const int stop = hooks.stop ? hooks.stop->load() : 0;
    while (accepting && stop == 0 && int(running.size()) < std::max(1, workers) && next < jobs.size()) {
      std::string error;
      const pid_t pid = spawn_cell(jobs[next], error);
      if (pid < 0) {
        if (!hooks.finished(next, CellResult{127, false, error})) accepting = false;
      } else {
        running.push_back({pid, next});
        hooks.started(next, fmt::format("pid {}", pid));
      }
      ++next;
    }
    if (running.empty()) break;
    if (stop > signalled) {
      for (const Running& r : running) ::kill(-r.pid, stop >= 2 ? SIGKILL : SIGTERM);
      signalled = stop;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (hooks.tick && std::chrono::steady_clock::now() - last_tick > std::chrono::seconds(1)) {
        hooks.tick();
        last_tick = std::chrono::steady_clock::now();
      }
      continue;
    }
    for (std::size_t i = 0; i < running.size(); ++i) {
      if (running[i].pid != done) continue;
      const std::size_t job = running[i].job;
      running.erase(running.begin() + std::ptrdiff_t(i));
      if (!hooks.finished(job, result_of(status, signalled))) accepting = false;
      break;
    }
  }
}

}  // namespace pnlidar::sweep
