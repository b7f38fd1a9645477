// CAN over UDP on loopback (issue 8): one 16-byte datagram per frame (serialize_frame: id, dlc,
// 3 pad bytes, 8 data bytes), between two endpoints on 127.0.0.1, so that an emulator can run in
// a second process without kernel CAN support (our machines have no CAN sockets, not even vcan).
// Point to point: frames sent go to the peer port, frames received from anyone on the local port
// are delivered (a datagram that is not a valid frame is dropped and counted in malformed()).
// Clock: std::chrono::steady_clock. Not thread-safe (one thread sends and receives).
#pragma once
#include <cstdint>
#include <functional>

#include "hal/wam/can_bus.h"

namespace grounded::hal::wam {

struct UdpCanBusOptions {
  int local_port = 0;   // 0: an ephemeral port (read it back with local_port())
  int remote_port = 0;  // the peer's port, 1..65535 (may be set later with set_remote_port)
  // Reply to whoever sent the last datagram (the emulator's side: the host's port is ephemeral).
  bool learn_remote = false;
};

class UdpCanBus : public CanBus {
 public:
  // Throws CanBusError if the socket cannot be opened or bound; std::invalid_argument for ports
  // outside 0..65535.
  explicit UdpCanBus(UdpCanBusOptions options);
  ~UdpCanBus() override;
  UdpCanBus(const UdpCanBus&) = delete;
  UdpCanBus& operator=(const UdpCanBus&) = delete;

  int local_port() const { return local_port_; }
  void set_remote_port(int port);
  int remote_port() const { return remote_port_; }
  std::uint64_t malformed() const { return malformed_; }
  // Sees every frame sent, with its send time (tests assert over every frame the host sent).
  // Called on the sending thread.
  using Monitor = std::function<void(const CanFrame& f, std::int64_t t_ns)>;
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  void send(const CanFrame& f) override;
  std::optional<CanFrame> receive(std::int64_t deadline_ns) override;
  std::int64_t now_ns() const override;
  std::string describe() const override;

 private:
  int fd_ = -1;
  int local_port_ = 0, remote_port_ = 0;
  bool learn_remote_ = false;
  std::uint64_t malformed_ = 0;
  Monitor monitor_;
};

}  // namespace grounded::hal::wam
