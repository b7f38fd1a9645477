#include "hal/wam/socket_can_bus.h"

#include <cerrno>
#include <cstring>

#if defined(__linux__)
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>
#endif

#include "hal/wam/fd_wait.h"

namespace grounded::hal::wam {

namespace {
std::string open_error(const std::string& name, const std::string& why) {
  return "SocketCAN: cannot open CAN interface '" + name + "': " + why;
}
}  // namespace

std::int64_t SocketCanBus::now_ns() const { return steady_now_ns(); }

#if defined(__linux__)

SocketCanBus::SocketCanBus(const std::string& name) : interface_(name) {
  if (name.empty() || name.size() >= IFNAMSIZ)
    throw std::invalid_argument("SocketCanBus: interface name '" + name + "' must be 1.." + std::to_string(IFNAMSIZ - 1) +
                                " characters");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int e = errno;
    std::string why = std::string("socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: ") + std::strerror(e);
    if (e == EAFNOSUPPORT) why += " (this kernel has no CAN support: load can and can_raw, or run on the robot's host)";
    throw CanBusError(open_error(name, why));
  }
  // Drop frames whose source node is the host (0): an inverted filter on the FROM bits.
  can_filter filter{};
  filter.can_id = (0u << 5) | CAN_INV_FILTER;
  filter.can_mask = 0x3E0;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, name.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) {
    const int e = errno;
    ::close(fd_);
    throw CanBusError(open_error(name, std::string("no such interface (") + std::strerror(e) + ")"));
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd_);
    throw CanBusError(open_error(name, std::string("bind failed: ") + std::strerror(e)));
  }
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

void SocketCanBus::send(const CanFrame& f) {
  static_assert(sizeof(can_frame) == sizeof(CanFrame), "CanFrame must match struct can_frame");
  can_frame out{};
  out.can_id = f.id;
  out.can_dlc = f.dlc;
  std::memcpy(out.data, f.data, 8);
  if (::write(fd_, &out, sizeof out) != static_cast<ssize_t>(sizeof out))
    throw CanBusError(describe() + ": write failed: " + std::strerror(errno) +
                      (errno == ENOBUFS ? " (transmit queue full: is the bus off or unterminated?)" : ""));
}

std::optional<CanFrame> SocketCanBus::receive(std::int64_t deadline_ns) {
  for (;;) {
    if (!wait_readable(fd_, deadline_ns, describe())) return std::nullopt;
    can_frame in{};
    const ssize_t n = ::read(fd_, &in, sizeof in);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw CanBusError(describe() + ": read failed: " + std::strerror(errno));
    }
    if (n != static_cast<ssize_t>(sizeof in) || (in.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) || in.can_dlc > 8)
      continue;  // extended, remote or error frames are not the puck protocol's
    CanFrame f;
    f.id = in.can_id & CAN_SFF_MASK;
    f.dlc = in.can_dlc;
    std::memcpy(f.data, in.data, 8);
    return f;
  }
}

#else

SocketCanBus::SocketCanBus(const std::string& name) : interface_(name) {
  throw CanBusError(open_error(name, "SocketCAN exists only on Linux"));
}
SocketCanBus::~SocketCanBus() = default;
void SocketCanBus::send(const CanFrame&) {}
std::optional<CanFrame> SocketCanBus::receive(std::int64_t) { return std::nullopt; }

#endif

}  // namespace grounded::hal::wam
