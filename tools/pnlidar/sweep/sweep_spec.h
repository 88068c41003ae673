#pragma once

// A sweep file (schema pnlidar.sweep/v1): base pipelines, axes of named values, the cells
// of their product, and the metrics to collect. Read whole and checked before anything runs;
// every problem carries the file:line:col it was written at.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pnlidar/diagnostics.h"

namespace pnlidar::sweep {

inline constexpr const char* kSweepSchema = "pnlidar.sweep/v1";

struct Override {
  std::string text;  // <stage>.<param>=<value>, <stage>.type=<type> or <stage>.inputs.<port>=<stream>
  SourceLocation where;
};

// One value of an axis: what a cell with it runs with.
struct AxisValue {
  std::string name;
  std::vector<Override> sets;
  std::map<std::string, std::string> env;  // variables the pipeline reads as ${VAR}
  std::optional<std::uint64_t> seed;       // replaces the pipeline's seed
  SourceLocation where;
};

struct Axis {
  std::string name;
  std::vector<AxisValue> values;
  bool seeds = false;  // written as a list of seeds: the report averages over it
  SourceLocation where;
};

struct BasePipeline {
  std::string name;
  std::filesystem::path path;  // absolute
  SourceLocation where;
};

// An include or exclude entry: axis name -> value name.
struct Selector {
  std::vector<std::pair<std::string, std::string>> picks;
  std::vector<SourceLocation> where;  // per pick
  SourceLocation at;
};

struct Metric {
  std::string path;  // dotted, into metrics.json, then timings.json
  SourceLocation where;
};

struct SlurmSettings {
  std::string partition;   // empty: the cluster's default
  std::string time_limit;  // sbatch --time; empty: the partition's
  int cpus_per_task = 1;
  std::vector<std::string> sbatch;  // extra sbatch flags, as written
};

struct SweepSpec {
  std::filesystem::path file;  // as given
  std::filesystem::path dir;   // its folder
  std::string name, description;
  std::vector<BasePipeline> pipelines;
  std::vector<Axis> axes;  // the pipelines are one more axis, named "pipeline", when there are several
  std::vector<Selector> exclude, include;
  std::vector<Metric> metrics;
  std::optional<int> workers;
  SlurmSettings slurm;
};

SweepSpec parse_sweep_text(const std::string& text, const std::string& file_label, const std::filesystem::path& dir,
                           Diagnostics& diags);
SweepSpec parse_sweep_file(const std::filesystem::path& file, Diagnostics& diags);

// One run of the sweep.
struct Cell {
  std::string name;  // its folder under cells/: the value names joined by "__"
  std::size_t pipeline = 0;
  std::vector<std::size_t> values;  // per axis of the spec, an index into its values
  std::vector<Override> sets;
  std::map<std::string, std::string> env;
  std::optional<std::uint64_t> seed;
};

// The product of the axes (and the pipelines), less what `exclude` names, plus what `include`
// adds, in file order. Problems in the selectors go to `diags`.
std::vector<Cell> expand_cells(const SweepSpec& spec, Diagnostics& diags);

// The value of `axis` in cell c ("pipeline" for the base pipeline's name).
std::string value_name(const SweepSpec& spec, const Cell& c, const std::string& axis);

}  // namespace pnlidar::sweep
