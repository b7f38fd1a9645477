#include "hal/wam/fd_wait.h"

#include <poll.h>
#include <time.h>

#include <algorithm>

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
    const std::int64_t left = std::max<std::int64_t>(0, deadline_ns - steady_now_ns());
    pollfd p{fd, POLLIN, 0};
    // Nanosecond timeout (ppoll): a 2 ms cycle cannot wait in poll's whole milliseconds.
    const timespec timeout{static_cast<time_t>(left / 1'000'000'000), static_cast<long>(left % 1'000'000'000)};
    const int r = ::ppoll(&p, 1, &timeout, nullptr);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw CanBusError(who + ": poll failed: " + std::strerror(errno));
    }
    if (r > 0) return true;
    if (steady_now_ns() >= deadline_ns) return false;
  }
}

}  // namespace grounded::hal::wam
