#include "hal/wam/virtual_can_bus.h"

#include <algorithm>
#include <cmath>

namespace grounded::hal::wam {

VirtualCanBus::VirtualCanBus(VirtualCanBusOptions options) : options_(options) {
  if (!std::isfinite(options_.bitrate) || options_.bitrate < 1e4 || options_.bitrate > 1e7)
    throw std::invalid_argument("VirtualCanBusOptions: bitrate " + std::to_string(options_.bitrate) +
                                " outside [1e4, 1e7] bit/s");
}

int VirtualCanBus::attach(VirtualNode& node) {
  nodes_.push_back(&node);
  return static_cast<int>(nodes_.size()) - 1;
}

std::int64_t VirtualCanBus::frame_ns(int dlc) const {
  return std::llround((47.0 + 8.0 * dlc) / options_.bitrate * 1e9);
}

void VirtualCanBus::transmit(const CanFrame& f, int sender, std::int64_t at_ns) {
  if (f.dlc > 8) throw std::invalid_argument("VirtualCanBus: dlc " + std::to_string(f.dlc) + " > 8");
  decode_id(f.id);  // throws for a non-11-bit id
  const std::int64_t t = std::max(at_ns, now_);
  if (monitor_) monitor_(f, sender, t);
  Pending p{f, sender, t, seq_++};
  if (fault_) {
    const FrameFault x = fault_(f, sender, t);
    if (x.drop) return;
    p.ready_ns += std::max<std::int64_t>(0, x.delay_ns);
    if (x.replace) p.frame = *x.replace;
  }
  pending_.push_back(p);
}

void VirtualCanBus::send(const CanFrame& f) { transmit(f, kHostSender, now_); }

void VirtualCanBus::deliver(const Pending& p) {
  ++delivered_;
  if (p.sender != kHostSender) host_inbox_.push_back(p.frame);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (static_cast<int>(i) != p.sender) nodes_[i]->on_frame(p.frame, now_, *this);
}

bool VirtualCanBus::step(std::int64_t t_ns) {
  constexpr std::int64_t never = std::numeric_limits<std::int64_t>::max();
  // Candidate events: the frame on the wire ends; the wire is free and a pending frame is ready;
  // a node wakes. Ties go in that order (a delivery can make a node answer at once).
  const std::int64_t end = on_wire_ ? wire_free_ns_ : never;
  std::int64_t start = never;
  if (!on_wire_)
    for (const Pending& p : pending_) start = std::min(start, std::max(p.ready_ns, wire_free_ns_));
  std::int64_t wake = never;
  std::size_t waker = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const std::int64_t w = nodes_[i]->next_wakeup_ns();
    if (w < wake) wake = w, waker = i;
  }
  const std::int64_t next = std::min({end, start, wake});
  if (next == never || next > t_ns) return false;
  now_ = std::max(now_, next);
  if (next == end) {
    const Pending p = *on_wire_;
    on_wire_.reset();
    deliver(p);
  } else if (next == start) {
    // Arbitration among the frames ready now: lowest id, then first queued.
    auto best = pending_.end();
    for (auto it = pending_.begin(); it != pending_.end(); ++it)
      if (it->ready_ns <= now_ &&
          (best == pending_.end() || it->frame.id < best->frame.id || (it->frame.id == best->frame.id && it->seq < best->seq)))
        best = it;
    on_wire_ = *best;
    pending_.erase(best);
    wire_free_ns_ = now_ + frame_ns(on_wire_->frame.dlc);
  } else {
    nodes_[waker]->wake(now_, *this);
  }
  return true;
}

void VirtualCanBus::run_until(std::int64_t t_ns) {
  while (step(t_ns)) {
  }
  now_ = std::max(now_, t_ns);
}

std::optional<CanFrame> VirtualCanBus::receive(std::int64_t deadline_ns) {
  while (host_inbox_.empty()) {
    if (!step(deadline_ns)) {
      now_ = std::max(now_, deadline_ns);
      return std::nullopt;
    }
  }
  CanFrame f = host_inbox_.front();
  host_inbox_.pop_front();
  return f;
}

}  // namespace grounded::hal::wam
