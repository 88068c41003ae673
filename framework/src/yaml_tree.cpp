#include "yaml_tree.h"

#include <cstdlib>

#include <yaml-cpp/yaml.h>

namespace pnlidar {

namespace {

SourceLocation at(const std::string& file, const YAML::Mark& m, int line_offset = 0, int col_offset = 0) {
  if (m.line < 0) return SourceLocation{file, 0, 0};
  return SourceLocation{file, m.line + 1 + line_offset, m.column + 1 + col_offset};
}

std::string substitute(const std::string& in, const SourceLocation& where, Diagnostics& diags) {
  if (in.find('$') == std::string::npos) return in;
  std::string out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '$' && i + 1 < in.size() && in[i + 1] == '$') {  // "$$" is a literal '$'
      out += '$';
      ++i;
      continue;
    }
    if (in[i] != '$' || i + 1 >= in.size() || in[i + 1] != '{') {
      out += in[i];
      continue;
    }
    auto close = in.find('}', i + 2);
    if (close == std::string::npos) {
      diags.add(where, "unterminated '${' in '" + in + "'");
      return in;
    }
    std::string body = in.substr(i + 2, close - i - 2);
    std::string name = body, fallback;
    bool has_fallback = false;
    if (auto p = body.find(":-"); p != std::string::npos) {
      name = body.substr(0, p);
      fallback = body.substr(p + 2);
      has_fallback = true;
    }
    const char* value = std::getenv(name.c_str());
    if (value && *value) out += value;
    else if (has_fallback) out += fallback;
    else diags.add(where, "environment variable '" + name + "' is not set (write ${" + name +
                              ":-default} to give a default)");
    i = close;
  }
  return out;
}

// "${VAR}" or "${VAR:-default}" and nothing else. Such a scalar takes the type its value
// reads as, quoted or not, so that a number can come from the environment in a flow map,
// where a reference must be quoted: {z_min: "${Z:-1.5}"} is the number 1.5.
bool is_one_reference(const std::string& s) {
  return s.size() > 3 && s.starts_with("${") && s.find('}') == s.size() - 1 && s.find("${", 2) == std::string::npos;
}

// yaml-cpp reads `{z_min: ${Z}}` as a nested flow map and fails; the message says why.
std::string reference_hint(const std::string& text, const YAML::Mark& m) {
  if (m.line < 0) return {};
  std::size_t begin = 0;
  for (int line = 0; line < m.line && begin != std::string::npos; ++line) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return {};
  const std::string line = text.substr(begin, text.find('\n', begin) - begin);
  if (line.find("${") == std::string::npos) return {};
  return " (in a flow map or list `{...}`, `[...]`, quote a ${...} reference: \"${VAR:-1.5}\"; it still reads as a "
         "number or a boolean when its value is one)";
}

struct Converter {
  std::string file;
  Diagnostics& diags;
  bool env;
  int line_offset = 0, col_offset = 0;

  ConfigNode convert(const YAML::Node& n) {
    ConfigNode out;
    out.where = at(file, n.Mark(), line_offset, col_offset);
    switch (n.Type()) {
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        out.kind = ConfigNode::Kind::Null;
        break;
      case YAML::NodeType::Scalar:
        out.kind = ConfigNode::Kind::Scalar;
        out.quoted = n.Tag() == "!" && !(env && is_one_reference(n.Scalar()));
        out.scalar = env ? substitute(n.Scalar(), out.where, diags) : n.Scalar();
        break;
      case YAML::NodeType::Sequence:
        out.kind = ConfigNode::Kind::Sequence;
        for (const auto& item : n) out.items.push_back(convert(item));
        break;
      case YAML::NodeType::Map:
        out.kind = ConfigNode::Kind::Map;
        for (auto it = n.begin(); it != n.end(); ++it) {
          SourceLocation key_at = at(file, it->first.Mark(), line_offset, col_offset);
          if (!it->first.IsScalar()) {
            diags.add(key_at, "keys must be plain names");
            continue;
          }
          std::string key = it->first.Scalar();
          if (out.find(key)) {
            diags.add(key_at, "key '" + key + "' appears twice");
            continue;
          }
          out.key_where.push_back(key_at);
          out.entries.emplace_back(key, convert(it->second));
        }
        break;
    }
    return out;
  }
};

}  // namespace

ConfigNode parse_yaml(const std::string& text, const std::string& file_label, Diagnostics& diags,
                      bool substitute_env) {
  try {
    YAML::Node root = YAML::Load(text);
    Converter c{file_label, diags, substitute_env};
    return c.convert(root);
  } catch (const YAML::Exception& e) {
    diags.add(at(file_label, e.mark), "YAML syntax error: " + e.msg + (substitute_env ? reference_hint(text, e.mark) : ""));
  }
  return {};
}

ConfigNode parse_yaml_value(const std::string& text, const SourceLocation& where, Diagnostics& diags) {
  try {
    YAML::Node root = YAML::Load(text);
    Converter c{where.file, diags, false, where.line - 1, where.column - 1};
    return c.convert(root);
  } catch (const YAML::Exception& e) {
    diags.add(where, "cannot read the value as YAML: " + e.msg);
  }
  return {};
}

ConfigNode parse_config_text(const std::string& text, const std::string& file_label, Diagnostics& diags,
                             bool substitute_env) {
  return parse_yaml(text, file_label, diags, substitute_env);
}

}  // namespace pnlidar
