// What a packet is about: the interaction it belongs to. Sensor sources fill
// it in; collecting nodes key their data sets by it. Empty strings and -1 mean
// "not about any particular one".
#pragma once

#include <compare>
#include <cstdint>
#include <string>

namespace grounded {

struct Metadata {
  std::string object;     // object name as in the object-set file
  int64_t trial = -1;     // trial index within the object, 0-based
  std::string behaviour;  // e.g. "drop_block"
  std::string block;      // block name (chapter 6 uses five blocks)
  std::string modality;   // e.g. "audio", "vision"

  auto operator<=>(const Metadata&) const = default;
  bool empty() const {
    return object.empty() && trial < 0 && behaviour.empty() && block.empty() && modality.empty();
  }
};

}  // namespace grounded
