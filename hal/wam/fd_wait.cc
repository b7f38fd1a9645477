#include "hal/wam/fd_wait.h"

#include <poll.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "hal/wam/can_bus.h"

namespace grounded::hal::wam {

std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool wait_readable(int fd, std::int64_t deadline_ns, const std::string& who) {
  for (;;) {
    const std::int64_t left = deadline_ns - steady_now_ns();
    pollfd p{fd, POLLIN, 0};
    // Round the wait up to whole milliseconds (poll's unit); a zero wait still polls once.
    const int r = ::poll(&p, 1, left <= 0 ? 0 : static_cast<int>((left + 999999) / 1000000));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw CanBusError(who + ": poll failed: " + std::strerror(errno));
    }
    if (r > 0) return true;
    if (steady_now_ns() >= deadline_ns) return false;
  }
}

}  // namespace grounded::hal::wam
