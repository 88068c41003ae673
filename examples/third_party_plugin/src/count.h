#pragma once

// The payload type this plugin defines. Streams are typed by the name given to
// PNLIDAR_PAYLOAD ("example.Count"), not by the C++ type, so another plugin that wants to
// read these streams includes this header (the struct's layout is its contract) and
// declares an input of type example::Count. Changing the layout means changing the name.

#include <cstdint>

#include "pnlidar/payload.h"

namespace example {

struct Count : pnlidar::Payload {
  PNLIDAR_PAYLOAD("example.Count");
  explicit Count(std::int64_t v = 0) : value(v) {}
  std::int64_t value;
};

}  // namespace example
