// Internal: a node that plays recorded packets back on a source's outputs.
#pragma once

#include <utility>
#include <vector>

#include "engine/node.h"

namespace grounded::detail {

class ReplaySourceNode : public Node {
 public:
  // (output port name, packet) in recorded order.
  explicit ReplaySourceNode(std::vector<std::pair<std::string, Packet>> packets) : packets_(std::move(packets)) {}

  Status process(Context& ctx) override {
    if (next_ == packets_.size()) {
      ctx.stop();
      return {};
    }
    auto& [port, packet] = packets_[next_++];
    ctx.emit_packet(port, std::move(packet));
    return {};
  }

 private:
  std::vector<std::pair<std::string, Packet>> packets_;
  size_t next_ = 0;
};

}  // namespace grounded::detail
