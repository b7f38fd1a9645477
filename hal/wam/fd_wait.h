// Shared by the file-descriptor transports (UdpCanBus, SocketCanBus): the steady clock they run
// on, and a wait for a descriptor to become readable by a deadline on that clock.
#pragma once
#include <cstdint>
#include <string>

namespace grounded::hal::wam {

std::int64_t steady_now_ns();
// True once fd is readable; false when deadline_ns (steady_now_ns clock) has passed with nothing
// to read. Retries on EINTR; throws CanBusError("<who>: poll failed: ...") on other errors.
bool wait_readable(int fd, std::int64_t deadline_ns, const std::string& who);

}  // namespace grounded::hal::wam
