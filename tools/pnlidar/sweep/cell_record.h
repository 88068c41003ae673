#pragma once

// What a sweep keeps of each cell in <output>/cells/<name>/: run.sh (the cell's command, to
// rerun it by hand), log.txt (its output) and cell.json (its state: pending, running, done,
// failed or killed, the exit code, the last lines of the log). Both executors read and write
// the same files, so a sweep started on one resumes on the other.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pnlidar::sweep {

enum class CellStatus { Pending, Queued, Running, Done, Failed, Killed };
const char* status_name(CellStatus s);

struct CellRecord {
  std::string name;
  CellStatus status = CellStatus::Pending;
  nlohmann::json axes = nlohmann::json::object();  // axis -> value name
  std::string command;   // run.sh's command line: a finished cell is never rerun with another
  std::string executor;  // local or slurm
  std::string job;       // the Slurm job (array id_task) when it ran there
  int exit_code = -1;    // -1: none yet
  std::string reason;    // why it failed or was killed
  std::string started, finished;  // ISO 8601, UTC
  double seconds = 0;
  int attempt = 0;  // 1 for the first run; resumed failures count up
  std::vector<std::string> log_tail;
};

nlohmann::json to_json(const CellRecord& r);
CellRecord record_from_json(const nlohmann::json& j);
std::optional<CellRecord> read_record(const std::filesystem::path& cell_dir);
// Atomically (a temporary file renamed over it).
void write_record(const std::filesystem::path& cell_dir, const CellRecord& r);

// One command line, every argument quoted for /bin/sh.
std::string shell_command(const std::vector<std::string>& argv);
// run.sh: exports `env`, then execs argv.
void write_run_script(const std::filesystem::path& cell_dir, const std::vector<std::string>& argv,
                      const std::map<std::string, std::string>& env);

// The last `lines` lines of a text file (none if it is missing).
std::vector<std::string> log_tail(const std::filesystem::path& file, std::size_t lines = 15);
// Whether the cell's run.json says the run went through to the end (not stopped, not failed).
bool run_completed(const std::filesystem::path& cell_dir);

std::string utc_now();
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace pnlidar::sweep
