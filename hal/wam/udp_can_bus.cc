#include "hal/wam/udp_can_bus.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/wam/fd_wait.h"

namespace grounded::hal::wam {

namespace {
void check_port(int port, const char* field) {
  if (port < 0 || port > 65535)
    throw std::invalid_argument(std::string("UdpCanBusOptions: ") + field + " " + std::to_string(port) + " outside 0..65535");
}
sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}
}  // namespace

UdpCanBus::UdpCanBus(UdpCanBusOptions options) : remote_port_(options.remote_port), learn_remote_(options.learn_remote) {
  check_port(options.local_port, "local_port");
  check_port(options.remote_port, "remote_port");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw CanBusError(std::string("udp CAN bus: socket() failed: ") + std::strerror(errno));
  sockaddr_in a = loopback(options.local_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd_);
    throw CanBusError("udp CAN bus: cannot bind 127.0.0.1:" + std::to_string(options.local_port) + ": " + std::strerror(e));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  local_port_ = ntohs(a.sin_port);
}

UdpCanBus::~UdpCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpCanBus::set_remote_port(int port) {
  check_port(port, "remote_port");
  remote_port_ = port;
}

std::string UdpCanBus::describe() const {
  return "udp CAN bus 127.0.0.1:" + std::to_string(local_port_) + "->" + std::to_string(remote_port_);
}

std::int64_t UdpCanBus::now_ns() const { return steady_now_ns(); }

void UdpCanBus::send(const CanFrame& f) {
  if (remote_port_ <= 0) throw CanBusError(describe() + ": no remote port set");
  std::uint8_t buf[16];
  serialize_frame(f, buf);
  const sockaddr_in to = loopback(remote_port_);
  if (::sendto(fd_, buf, sizeof buf, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 16) {
    // Nobody listening on loopback (ECONNREFUSED from an earlier datagram): the peer is gone,
    // which the receiving side's deadlines report; a datagram lost is a frame lost.
    if (errno != ECONNREFUSED) throw CanBusError(describe() + ": sendto failed: " + std::strerror(errno));
  }
  if (monitor_) monitor_(f, now_ns());
}

std::optional<CanFrame> UdpCanBus::receive(std::int64_t deadline_ns) {
  for (;;) {
    if (!wait_readable(fd_, deadline_ns, describe())) return std::nullopt;
    std::uint8_t buf[32];
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == ECONNREFUSED) continue;
      throw CanBusError(describe() + ": recv failed: " + std::strerror(errno));
    }
    if (n != 16) {
      ++malformed_;
      continue;
    }
    if (learn_remote_ && from_len >= sizeof from && from.sin_family == AF_INET) remote_port_ = ntohs(from.sin_port);
    try {
      return deserialize_frame(buf);
    } catch (const std::invalid_argument&) {
      ++malformed_;
    }
  }
}

}  // namespace grounded::hal::wam
