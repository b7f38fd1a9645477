// What every behaviour returns (issue 6): its name and when it ran on the session clock, so a
// protocol can cut the sensor streams into interactions and tag them with the behaviour.
#pragma once
#include <cstdint>
#include <string>

namespace grounded::hal {

struct BehaviourSpan {
  std::string name;           // "grasp_block", "drop_block", ...
  std::int64_t start_ns = 0;  // session clock when the behaviour began
  std::int64_t end_ns = 0;    // and when it returned
};

}  // namespace grounded::hal
