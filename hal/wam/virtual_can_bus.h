// An in-process CAN bus on simulated time (issue 8): the WAM driver's test transport.
//
// The bus is itself the host's endpoint (a CanBus); emulated devices attach as VirtualNodes and
// see every frame delivered on the bus except their own (CAN is broadcast). Time is simulated,
// int64 ns, and moves only inside receive() / run_until(): frames occupy the wire for their
// nominal length at the bitrate, (47 + 8 * dlc) bits (stuffing bits are not modelled, so the bus
// is about 10-20 % faster than a real one), one at a time; when the wire frees, the pending frame
// with the lowest id wins arbitration (ties: first queued). Nodes may ask to be woken at a time
// (periodic broadcasts, physics steps). Everything is a deterministic function of the calls.
//
// Faults for tests: a FaultHook sees every frame as it is queued and may drop it, delay its
// start or replace its bytes (a corrupt frame). A Monitor sees every frame as queued, before the
// hook, with its sender (-1 = host): tests assert over every frame the host ever sent.
// Not thread-safe. Attached nodes are not owned and must outlive the bus's use.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <vector>

#include "hal/wam/can_bus.h"

namespace grounded::hal::wam {

class VirtualCanBus;

class VirtualNode {
 public:
  virtual ~VirtualNode() = default;
  // A frame from another endpoint finished transmission at t_ns.
  virtual void on_frame(const CanFrame& f, std::int64_t t_ns, VirtualCanBus& bus) = 0;
  // The next time this node wants wake() (INT64_MAX: never).
  virtual std::int64_t next_wakeup_ns() const { return std::numeric_limits<std::int64_t>::max(); }
  virtual void wake(std::int64_t /*t_ns*/, VirtualCanBus& /*bus*/) {}
};

struct FrameFault {
  bool drop = false;
  std::int64_t delay_ns = 0;          // added before the frame may start
  std::optional<CanFrame> replace;    // sent instead of the frame (corruption)
};

struct VirtualCanBusOptions {
  double bitrate = 1e6;  // bit/s: the WAM's 1 Mbit/s
};

class VirtualCanBus : public CanBus {
 public:
  using FaultHook = std::function<FrameFault(const CanFrame& f, int sender, std::int64_t t_ns)>;
  using Monitor = std::function<void(const CanFrame& f, int sender, std::int64_t t_ns)>;
  static constexpr int kHostSender = -1;

  explicit VirtualCanBus(VirtualCanBusOptions options = {});

  // Attached nodes are identified by their attach index (0, 1, ...) as senders.
  int attach(VirtualNode& node);
  void set_fault_hook(FaultHook hook) { fault_ = std::move(hook); }
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  // Queues a frame from node `sender` (its attach index) to start no earlier than at_ns
  // (>= now). Called by nodes from on_frame / wake.
  void transmit(const CanFrame& f, int sender, std::int64_t at_ns);
  // Runs the bus until t_ns, delivering frames and waking nodes on the way.
  void run_until(std::int64_t t_ns);

  // CanBus, the host's endpoint.
  void send(const CanFrame& f) override;
  std::optional<CanFrame> receive(std::int64_t deadline_ns) override;
  std::int64_t now_ns() const override { return now_; }
  std::string describe() const override { return "virtual CAN bus"; }

  // Wire time of a frame of `dlc` bytes at the bitrate, ns.
  std::int64_t frame_ns(int dlc) const;
  std::uint64_t frames_delivered() const { return delivered_; }

 private:
  struct Pending {
    CanFrame frame;
    int sender;
    std::int64_t ready_ns;
    std::uint64_t seq;
  };
  // Performs the next event at or before t_ns; false if there is none.
  bool step(std::int64_t t_ns);
  void deliver(const Pending& p);

  VirtualCanBusOptions options_;
  std::vector<VirtualNode*> nodes_;
  std::vector<Pending> pending_;
  std::optional<Pending> on_wire_;
  std::int64_t wire_free_ns_ = 0;
  std::deque<CanFrame> host_inbox_;
  std::int64_t now_ = 0;
  std::uint64_t seq_ = 0, delivered_ = 0;
  FaultHook fault_;
  Monitor monitor_;
};

}  // namespace grounded::hal::wam
