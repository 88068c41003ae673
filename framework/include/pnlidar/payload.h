#pragma once

#include <concepts>
#include <memory>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "pnlidar/export.h"

namespace pnlidar {

// Base of everything that travels on a stream or sits in a shared resource.
//
// Payload identity is a string (`kTypeName`), never a type_info address: plugins are
// loaded with RTLD_LOCAL and type_info identity does not survive that reliably. A payload
// is immutable once emitted; streams hand out shared pointers to const.
class PNLIDAR_API Payload {
 public:
  virtual ~Payload();
  virtual std::string_view type_name() const noexcept = 0;
  // A JSON view of the payload for sinks.jsonl and tools: what a reader outside needs (a
  // point cloud gives its header and size, not its points). Default: {"type": ...}.
  virtual nlohmann::json to_json() const;
};

// Put inside a payload class: declares its stream type name, e.g.
//   struct ClusterList : Payload { PNLIDAR_PAYLOAD("pnlidar.ClusterList"); ... };
#define PNLIDAR_PAYLOAD(NAME)                           \
  static constexpr std::string_view kTypeName = NAME;   \
  std::string_view type_name() const noexcept override { return kTypeName; }

template <class T>
concept PayloadType = std::derived_from<T, Payload> && requires {
  { T::kTypeName } -> std::convertible_to<std::string_view>;
};

using Packet = std::shared_ptr<const Payload>;

// Type name accepted by an input port that takes any payload (generic sinks, loggers).
inline constexpr std::string_view kAnyPayload = "*";

// The payload as T, or nullptr when it holds another type.
template <PayloadType T>
std::shared_ptr<const T> payload_cast(const Packet& p) {
  if (!p || p->type_name() != T::kTypeName) return nullptr;
  return std::static_pointer_cast<const T>(p);
}

}  // namespace pnlidar
