// The emulated WAM as a second process (issue 8): the puck emulator (pucks 1-7, safety module,
// hand 11-14) on an in-process VirtualCanBus, bridged frame by frame to a UdpCanBus endpoint on
// 127.0.0.1, its bus time following the steady clock, so that a driver in another process
// (`--hal wam:udp:127.0.0.1:PORT`) talks CAN-over-UDP to it as it would to a WAM on SocketCAN.
//
// The arm and hand are those of an ODE simulation (sim::World with the robot, no objects;
// SimWorldPlant) or, with `rigid`, the emulator's own rigid model. The emulated pendant presses
// Shift-Activate `activate_after_s` after the host's first position request to group 4 (the end
// of its start-up), as an operator would; 0 leaves the arm idle.
//
// Bridge: every datagram from the host is queued on the virtual bus at the bus time it arrived;
// the bus runs to the present between datagrams (listening at most `poll_s` at a time), and every
// frame it delivers to the host leaves as one datagram to whoever sent the last one. A machine
// too slow to simulate in real time answers late, which the driver's deadlines report.
// Not thread-safe; run() blocks.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace grounded::hal::wam {

struct UdpEmulatorOptions {
  int port = 0;                 // local UDP port, 0..65535 (0: ephemeral, see port())
  std::uint64_t seed = 1;       // the simulated world's seed
  bool rigid = false;           // the emulator's rigid arm model instead of the ODE world's arm
  double activate_after_s = 0.1;  // Shift-Activate after the host's first cycle; 0: never; [0, 60]
  double poll_s = 0.0001;       // longest wait for a datagram between bus steps; (0, 0.001]
  int realtime_priority = 40;   // SCHED_FIFO for the process (run_udp_emulator_main); 0: normal
};

// Parses `wam-emulator` arguments (--udp PORT, --seed S, --rigid, --activate-after S,
// --no-activate, --priority P); throws std::invalid_argument naming the flag and the value.
UdpEmulatorOptions parse_udp_emulator_args(const std::vector<std::string>& args);

class UdpEmulator {
 public:
  // Binds the port (CanBusError if it cannot), builds the world or the plant.
  explicit UdpEmulator(UdpEmulatorOptions options);
  ~UdpEmulator();
  int port() const;
  // Serves until `stop` becomes true.
  void run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole process: parses args, prints "wam-emulator listening on udp 127.0.0.1:PORT" on
// stdout (flushed), serves until SIGINT/SIGTERM. Returns the exit status; errors on stderr.
int run_udp_emulator_main(const std::vector<std::string>& args);

}  // namespace grounded::hal::wam
