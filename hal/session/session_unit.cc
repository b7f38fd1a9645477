#include "hal/session/session_unit.h"

#include <stdexcept>

namespace grounded::hal {

void shift_clock(UnitResult& r, std::int64_t ns, double seconds) {
  for (RecordedInteraction& x : r.interactions) {
    x.start_ns += ns;
    x.end_ns += ns;
    for (auto& f : x.rgbd) f.time_ns += ns;
    for (auto& f : x.camera) f.time_ns += ns;
    for (auto& s : x.proprio) s.time_ns += ns;
    x.audio.time_ns += ns;
  }
  // Times are whole nanoseconds below 2^53, so they are exact in the answers' doubles.
  for (RobotEvent& e : r.events) {
    e.time_ns += ns;
    switch (e.kind) {
      case RobotEventKind::Start:       // [now_ns, ...]
      case RobotEventKind::Wait:        // [now_ns after]
      case RobotEventKind::JointState:  // [time_ns, q..., dq..., tau...]
        if (!e.answer.empty()) e.answer[0] = double(std::int64_t(e.answer[0]) + ns);
        break;
      case RobotEventKind::SimulatedSeconds:
        if (!e.answer.empty()) e.answer[0] += seconds;
        break;
      default:
        break;
    }
  }
}

void rethrow_unit_error(const UnitResult& r) {
  switch (r.error) {
    case UnitResult::Error::None: return;
    case UnitResult::Error::InvalidArgument: throw std::invalid_argument(r.error_message);
    case UnitResult::Error::Runtime: throw std::runtime_error(r.error_message);
  }
}

}  // namespace grounded::hal
