#include "cell_record.h"

#include <chrono>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/chrono.h>
#include <fmt/format.h>

namespace pnlidar::sweep {

namespace fs = std::filesystem;

namespace {
constexpr const char* kStatusNames[] = {"pending", "queued", "running", "done", "failed", "killed"};

CellStatus status_from(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == kStatusNames[i]) return CellStatus(i);
  return CellStatus::Pending;
}

std::string sh_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+./:=,@") ==
                        std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

const char* status_name(CellStatus s) { return kStatusNames[int(s)]; }

nlohmann::json to_json(const CellRecord& r) {
  return {{"name", r.name},           {"status", status_name(r.status)},
          {"axes", r.axes},           {"command", r.command},
          {"executor", r.executor},   {"job", r.job},
          {"exit_code", r.exit_code}, {"reason", r.reason},
          {"started", r.started},     {"finished", r.finished},
          {"seconds", r.seconds},     {"attempt", r.attempt},
          {"log_tail", r.log_tail}};
}

CellRecord record_from_json(const nlohmann::json& j) {
  CellRecord r;
  r.name = j.value("name", "");
  r.status = status_from(j.value("status", "pending"));
  r.axes = j.value("axes", nlohmann::json::object());
  r.command = j.value("command", "");
  r.executor = j.value("executor", "");
  r.job = j.value("job", "");
  r.exit_code = j.value("exit_code", -1);
  r.reason = j.value("reason", "");
  r.started = j.value("started", "");
  r.finished = j.value("finished", "");
  r.seconds = j.value("seconds", 0.0);
  r.attempt = j.value("attempt", 0);
  r.log_tail = j.value("log_tail", std::vector<std::string>{});
  return r;
}

std::optional<CellRecord> read_record(const fs::path& cell_dir) {
  std::ifstream in(cell_dir / "cell.json");
  if (!in) return std::nullopt;
  try {
    return record_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // cut short by a crash: the cell is run again
  }
}

void write_text_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  }
  fs::rename(tmp, file);
}

void write_record(const fs::path& cell_dir, const CellRecord& r) {
  write_text_atomically(cell_dir / "cell.json", to_json(r).dump(2) + "\n");
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + sh_quote(a);
  return out;
}

void write_run_script(const fs::path& cell_dir, const std::vector<std::string>& argv,
                      const std::map<std::string, std::string>& env) {
  std::string text = "#!/bin/sh\n# One cell of a pnlidar sweep; run it again by hand with: sh " +
                     sh_quote((cell_dir / "run.sh").string()) + "\n";
  for (const auto& [k, v] : env) text += "export " + k + "=" + sh_quote(v) + "\n";
  text += "exec " + shell_command(argv) + "\n";
  write_text_atomically(cell_dir / "run.sh", text);
  fs::permissions(cell_dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

std::vector<std::string> log_tail(const fs::path& file, std::size_t lines) {
  std::ifstream in(file);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    // Progress bars redraw with carriage returns: keep what the last one says.
    if (const auto cr = line.find_last_of('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  return {tail.begin(), tail.end()};
}

bool run_completed(const fs::path& cell_dir) {
  std::ifstream in(cell_dir / "run.json");
  if (!in) return false;
  try {
    return nlohmann::json::parse(in).value("outcome", "") == "completed";
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::string utc_now() {
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

}  // namespace pnlidar::sweep
