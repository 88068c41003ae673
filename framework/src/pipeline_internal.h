#pragma once

// Pieces of pipeline parsing shared with the test harness (not a public header).

#include "pnlidar/config_node.h"
#include "pnlidar/pipeline.h"

namespace pnlidar {

StageConfig read_stage_config(const ConfigNode& n, std::size_t index, Diagnostics& d);

}  // namespace pnlidar
