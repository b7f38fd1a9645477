// Helpers shared by the vision node adapters. Engine-facing: include only
// from *_node.cc files.
#pragma once

#include <memory>
#include <string>

#include "engine/node.h"

namespace grounded::vision {

// Interactions are delimited by the packets' Metadata: a change of (object,
// trial, behaviour) ends the current one; so does end of stream.
class InteractionSplitter {
 public:
  // True when the packet at this timestamp starts a new interaction while one
  // with frames is open: the caller flushes the open one (meta() still names
  // it) and then calls begin().
  bool ends_current(const Context& ctx) const {
    if (frames_ == 0) return false;
    return !same_interaction(current(ctx), *meta_);
  }
  void begin(const Context& ctx) {
    auto m = ctx.current_meta();
    meta_ = m ? m : std::make_shared<const Metadata>();
    frames_ = 0;
  }
  void add_frame(const Context& ctx) {
    if (frames_ == 0) begin(ctx);
    ++frames_;
  }
  size_t frames() const { return frames_; }
  const std::shared_ptr<const Metadata>& meta() const { return meta_; }
  void clear() { frames_ = 0; }

 private:
  static Metadata current(const Context& ctx) {
    auto m = ctx.current_meta();
    return m ? *m : Metadata();
  }
  static bool same_interaction(const Metadata& a, const Metadata& b) {
    return a.object == b.object && a.trial == b.trial && a.behaviour == b.behaviour;
  }
  std::shared_ptr<const Metadata> meta_ = std::make_shared<const Metadata>();
  size_t frames_ = 0;
};

}  // namespace grounded::vision
