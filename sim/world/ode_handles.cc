#include "sim/world/ode_handles.h"

#include <mutex>

namespace grounded::sim {

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

}  // namespace grounded::sim
