#include "pnlidar/types/feature_set.h"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace pnlidar {

namespace {

std::uint32_t count_of(const nlohmann::json& j, const char* key, std::int64_t at_least, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_integer())
    throw std::invalid_argument(fmt::format("{}'{}' must be an integer", where, key));
  const auto v = it->get<std::int64_t>();
  if (v < at_least || v > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument(fmt::format("{}'{}' = {}; must be at least {}", where, key, v, at_least));
  return std::uint32_t(v);
}

std::vector<FeatureBlock> layout_of(const nlohmann::json& j, std::uint32_t dimension) {
  std::vector<FeatureBlock> layout;
  const auto it = j.find("layout");
  if (it == j.end() || it->is_null()) return layout;
  if (!it->is_array()) throw std::invalid_argument("'layout' must be a list of {name, offset, size}");
  std::uint32_t next = 0;
  for (std::size_t k = 0; k < it->size(); ++k) {
    const nlohmann::json& part = (*it)[k];
    const std::string where = fmt::format("layout[{}]: ", k);
    if (!part.is_object() || !part.contains("name") || !part["name"].is_string() ||
        part["name"].get<std::string>().empty())
      throw std::invalid_argument(where + "a part needs a name");
    FeatureBlock block{part["name"].get<std::string>(), count_of(part, "offset", 0, where), count_of(part, "size", 1, where)};
    if (block.offset != next)
      throw std::invalid_argument(fmt::format("{}'{}' starts at {}; the parts before it end at {}", where, block.name,
                                              block.offset, next));
    next = block.offset + block.size;
    layout.push_back(std::move(block));
  }
  if (!layout.empty() && next != dimension)
    throw std::invalid_argument(fmt::format("the layout covers {} values of the dimension {}", next, dimension));
  return layout;
}

}  // namespace

std::vector<std::string> FeatureSetDescription::names() const {
  std::vector<std::string> out;
  for (const FeatureBlock& b : layout) out.push_back(b.name);
  return out;
}

nlohmann::json FeatureSetDescription::to_json() const {
  nlohmann::json j{{"signature", signature}, {"dimension", dimension}};
  if (!layout.empty()) {
    nlohmann::json parts = nlohmann::json::array();
    for (const FeatureBlock& b : layout) parts.push_back({{"name", b.name}, {"offset", b.offset}, {"size", b.size}});
    j["layout"] = std::move(parts);
  }
  return j;
}

bool FeatureSetDescription::announced_in(const nlohmann::json& announcement) {
  return announcement.is_object() && announcement.contains("signature");
}

FeatureSetDescription FeatureSetDescription::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("a feature set is described by {signature, dimension, layout}");
  const auto sig = j.find("signature");
  if (sig == j.end() || !sig->is_string() || sig->get<std::string>().empty())
    throw std::invalid_argument("'signature' must be a non-empty string");
  FeatureSetDescription d;
  d.signature = sig->get<std::string>();
  d.dimension = count_of(j, "dimension", 1, "");
  d.layout = layout_of(j, d.dimension);
  return d;
}

}  // namespace pnlidar
