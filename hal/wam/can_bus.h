// A CAN transport as the WAM driver sees it (issue 8): send a frame, receive the next frame up to a
// deadline, read the transport's clock. Three implementations share the CanFrame codec:
// VirtualCanBus (in-process, simulated time, deterministic: the test transport), UdpCanBus (one
// 16-byte datagram per frame on loopback, a second process) and SocketCanBus (Linux SocketCAN,
// the real robot).
//
// Clock: int64 nanoseconds. Simulated time on the virtual bus (it moves only inside receive());
// the steady clock on the real transports. A host endpoint never receives the frames it sent
// (SocketCAN is filtered the same way). Not thread-safe: one driver owns one bus.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "hal/wam/can_frame.h"

namespace grounded::hal::wam {

// A transport failure (cannot open, send or receive); the message names the transport.
class CanBusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // Queues f for transmission; throws CanBusError if the transport failed.
  virtual void send(const CanFrame& f) = 0;
  // The next frame for this endpoint, waiting at most until deadline_ns (on now_ns()'s clock);
  // nullopt if none came by then, and then now_ns() >= deadline_ns. Throws CanBusError.
  virtual std::optional<CanFrame> receive(std::int64_t deadline_ns) = 0;
  virtual std::int64_t now_ns() const = 0;
  // "virtual", "udp 127.0.0.1:5000->5001", "socketcan can0": for error messages.
  virtual std::string describe() const = 0;
};

// 16-byte wire form of a frame for datagram transports (struct can_frame's layout, id little-endian).
void serialize_frame(const CanFrame& f, std::uint8_t out[16]);
// Throws std::invalid_argument if the id is not 11-bit or dlc > 8.
CanFrame deserialize_frame(const std::uint8_t in[16]);

}  // namespace grounded::hal::wam
