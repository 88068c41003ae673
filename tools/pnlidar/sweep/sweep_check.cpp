#include "sweep_check.h"

#include <cstdlib>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "pnlidar/pipeline.h"

namespace pnlidar::sweep {

namespace {

// Sets the cell's variables for as long as it lives and puts back what was there: pipelines
// read ${VAR} while they are parsed.
class ScopedEnvironment {
 public:
  explicit ScopedEnvironment(const std::map<std::string, std::string>& env) {
    for (const auto& [k, v] : env) {
      const char* old = std::getenv(k.c_str());
      saved_.emplace_back(k, old ? std::optional<std::string>(old) : std::nullopt);
      ::setenv(k.c_str(), v.c_str(), 1);
    }
  }
  ~ScopedEnvironment() {
    for (const auto& [k, v] : saved_) {
      if (v) ::setenv(k.c_str(), v->c_str(), 1);
      else ::unsetenv(k.c_str());
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

Diagnostics check_cell(const SweepSpec& spec, const Cell& c, const StageRegistry& registry) {
  Diagnostics d;
  ScopedEnvironment env(c.env);
  PipelineSpec p = parse_pipeline_file(spec.pipelines[c.pipeline].path, d);
  if (!d.empty() && p.stages.empty()) return d;
  for (const Override& o : c.sets) {
    p.overrides.push_back(o.text);
    apply_override(p, o.text, o.where, d);
  }
  if (c.seed) p.seed = *c.seed;
  validate_pipeline(std::move(p), registry, d);
  return d;
}

}  // namespace

void check_cells(const SweepSpec& spec, const std::vector<Cell>& cells, const StageRegistry& registry,
                 Diagnostics& diags) {
  struct Seen {
    Diagnostic diagnostic;
    std::string first_cell;
    std::size_t cells = 0;
  };
  std::vector<Seen> seen;
  std::map<std::string, std::size_t> index;
  for (const Cell& c : cells) {
    const Diagnostics found = check_cell(spec, c, registry);
    for (const Diagnostic& item : found.items()) {
      auto [it, fresh] = index.emplace(item.str(), seen.size());
      if (fresh) seen.push_back({item, c.name, 0});
      ++seen[it->second].cells;
    }
  }
  for (Seen& s : seen) {
    s.diagnostic.message += s.cells == 1 ? fmt::format(" [cell {}]", s.first_cell)
                                         : fmt::format(" [{} cells, the first {}]", s.cells, s.first_cell);
    diags.add(std::move(s.diagnostic));
  }
}

}  // namespace pnlidar::sweep
