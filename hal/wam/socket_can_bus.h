// Linux SocketCAN transport (issue 8): a raw CAN socket (PF_CAN, SOCK_RAW, CAN_RAW) bound to an
// interface such as "can0", exchanging 16-byte struct can_frame; frames sent by the host (source
// node 0) are filtered out on receive, as libbarrett's setup does. The bus must already be up at
// 1 Mbit/s (docs/hal.md: `ip link set can0 up type can bitrate 1000000`).
//
// Not testable on our machines (no CAN sockets, not even vcan): opening throws CanBusError
// naming the interface and the reason (e.g. "this kernel has no CAN support"). On a non-Linux
// build the constructor always throws. Clock: steady_clock. Not thread-safe.
#pragma once
#include <string>

#include "hal/wam/can_bus.h"

namespace grounded::hal::wam {

class SocketCanBus : public CanBus {
 public:
  // Throws std::invalid_argument for an empty or too long (>= 16 chars) interface name, and
  // CanBusError naming the interface if the socket cannot be opened, found or bound.
  explicit SocketCanBus(const std::string& interface_name);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  void send(const CanFrame& f) override;
  std::optional<CanFrame> receive(std::int64_t deadline_ns) override;
  std::int64_t now_ns() const override;
  std::string describe() const override { return "socketcan " + interface_; }

 private:
  std::string interface_;
  int fd_ = -1;
};

}  // namespace grounded::hal::wam
