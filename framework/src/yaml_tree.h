#pragma once

// Reading YAML into ConfigNode trees (not a public header: yaml-cpp stays private).

#include <string>

#include "pnlidar/config_node.h"
#include "pnlidar/diagnostics.h"

namespace pnlidar {

// Parses `text`; syntax errors go to `diags` with file:line:col. ${VAR} and
// ${VAR:-default} in scalars are replaced from the environment when `substitute_env`.
ConfigNode parse_yaml(const std::string& text, const std::string& file_label, Diagnostics& diags,
                      bool substitute_env = true);

// Locations inside a --set value start at column `column_offset` + 1 of "--set[i]".
ConfigNode parse_yaml_value(const std::string& text, const SourceLocation& at, Diagnostics& diags);

}  // namespace pnlidar
