#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pnlidar/diagnostics.h"
#include "pnlidar/export.h"

namespace pnlidar {

// A configuration value as written in a pipeline file (or a --set argument), with the
// place every part of it came from. The framework reads YAML into this once, so that no
// stage ever sees a raw YAML node and every message can say file:line:col.
struct ConfigNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;     // Scalar: the text as written (after ${ENV} substitution)
  bool quoted = false;    // Scalar: written in quotes (so "1" is a string, not a number)
  std::vector<ConfigNode> items;                          // Sequence
  std::vector<std::pair<std::string, ConfigNode>> entries;  // Map, in file order
  std::vector<SourceLocation> key_where;                  // Map: where each key is written
  SourceLocation where;

  // Declared here, defined after the struct: clang with libstdc++ instantiates
  // std::pair<std::string, ConfigNode> while checking the implicit ones, before ConfigNode
  // is complete.
  ConfigNode();
  ConfigNode(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode& operator=(ConfigNode&&) noexcept;
  ~ConfigNode();

  bool is_map() const { return kind == Kind::Map; }
  bool is_scalar() const { return kind == Kind::Scalar; }
  bool is_sequence() const { return kind == Kind::Sequence; }
  const ConfigNode* find(const std::string& key) const;
};

inline ConfigNode::ConfigNode() = default;
inline ConfigNode::ConfigNode(const ConfigNode&) = default;
inline ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
inline ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
inline ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
inline ConfigNode::~ConfigNode() = default;

inline const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

// Reads YAML text into a ConfigNode tree; syntax errors go to `diags` as file_label:line:col.
// With `substitute_env`, ${VAR} and ${VAR:-default} in scalars are replaced from the
// environment. For the files that sit beside pipelines (sweeps, ...).
PNLIDAR_API ConfigNode parse_config_text(const std::string& text, const std::string& file_label, Diagnostics& diags,
                                         bool substitute_env = false);

}  // namespace pnlidar
