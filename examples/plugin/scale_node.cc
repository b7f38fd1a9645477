// example.Scale: multiplies every value of a Matrix by a factor. The whole of
// an out-of-tree node type: a contract, a process(), one registration line.
#include <grounded/engine/registry.h>
#include <grounded/nodes/data/table.h>

namespace example {

class ScaleNode : public grounded::Node {
 public:
  static grounded::Contract contract() {
    return grounded::Contract("example.Scale", "Multiplies every value of a matrix by a factor")
        .input("in", "Matrix", "values")
        .output("out", "Matrix", "values times factor, same names")
        .param_float("factor", 2.0, "the multiplier", -1e6, 1e6);
  }

  grounded::Status process(grounded::Context& ctx) override {
    grounded::data::Table t = ctx.input<grounded::data::Table>("in");  // a copy we may change
    t.values *= ctx.param<double>("factor");
    ctx.emit("out", std::move(t));
    return {};
  }
};
GROUNDED_REGISTER_NODE(ScaleNode);

}  // namespace example
