// io.WriteJson: puts its input into results.json under this node's id.
#include "engine/registry.h"

namespace grounded::io {

class WriteJsonNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.WriteJson", "Stores each input packet's JSON form in results.json under the node id")
        .input("in", "Any", "any stream whose type has a JSON form")
        .param_bool("all", false, "keep every packet as a list (default: the last one)");
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("in");
    if (!p.type().to_json) return node_error(ctx, "type " + p.type().name + " has no JSON form");
    nlohmann::json value = p.type().to_json(p.raw());
    if (ctx.param<bool>("all")) {
      if (!ctx.result().is_array()) ctx.result() = nlohmann::json::array();
      ctx.result().push_back(std::move(value));
    } else {
      ctx.result() = std::move(value);
    }
    return {};
  }
};
GROUNDED_REGISTER_NODE(WriteJsonNode);

}  // namespace grounded::io
