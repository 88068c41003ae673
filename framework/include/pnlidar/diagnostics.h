#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pnlidar/export.h"

namespace pnlidar {

// Where a configuration value came from: a pipeline file, or a --set argument.
struct SourceLocation {
  std::string file;  // empty when unknown
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  bool known() const { return !file.empty(); }
  // "file:line:col" (or just "file" when line is unknown).
  PNLIDAR_API std::string str() const;
};

// One problem found in a configuration, with everything a user needs to find it.
struct Diagnostic {
  SourceLocation where;
  std::string stage;       // instance name, empty for pipeline-level problems
  std::string stage_type;  // e.g. "clustering.adaptive", may be empty
  std::string message;

  // "<file>:<line>:<col>: stage '<name>' (<type>): <message>"
  PNLIDAR_API std::string str() const;
};

// Collects every problem before anything fails, so one run shows them all.
class PNLIDAR_API Diagnostics {
 public:
  void add(Diagnostic d);
  void add(SourceLocation where, std::string message);
  void merge(const Diagnostics& other);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  // All diagnostics, one per line.
  std::string str() const;

 private:
  std::vector<Diagnostic> items_;
};

// Thrown for configuration problems (exit code 2 from the CLI: nothing ran).
class PNLIDAR_API ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(Diagnostics diagnostics);
  explicit ConfigError(const std::string& message);
  ~ConfigError() override;
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Thrown for failures while frames run (exit code 1 from the CLI).
class PNLIDAR_API RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~RuntimeError() override;
};

// Thrown by a stage's open() for a parameter whose value is valid on its own but unusable
// (a model file that does not exist, ...). The framework adds the parameter's location.
class PNLIDAR_API ParamError : public std::runtime_error {
 public:
  ParamError(std::string param, const std::string& message);
  ~ParamError() override;
  const std::string& param() const { return param_; }

 private:
  std::string param_;
};

// Closest candidates to `word` by edit distance, for "did you mean" hints ("" if none).
PNLIDAR_API std::string did_you_mean(const std::string& word,
                                     const std::vector<std::string>& candidates);

}  // namespace pnlidar
