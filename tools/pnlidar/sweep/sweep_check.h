#pragma once

// Checks every cell of a sweep before any runs: its pipeline parsed with the cell's
// environment, its overrides applied where the sweep file writes them, its seed, and the
// whole validated against the loaded plugins. One message per problem, however many cells
// share it.

#include <vector>

#include "pnlidar/diagnostics.h"
#include "pnlidar/registry.h"
#include "sweep_spec.h"

namespace pnlidar::sweep {

void check_cells(const SweepSpec& spec, const std::vector<Cell>& cells, const StageRegistry& registry,
                 Diagnostics& diags);

}  // namespace pnlidar::sweep
