// cluster.ZScore: column-wise z-score of a Matrix (nodes/cluster/occurrence.h),
// as Griffith (2011, ch. 4) normalises occurrence counts per class.
#include "engine/registry.h"
#include "nodes/cluster/occurrence.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::cluster {

class ZScoreNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.ZScore",
                    "Z-normalises each column across rows, (x - mean) / sd (chapter 4 occurrence vectors)")
        .input("in", "Matrix", "rows are items")
        .output("out", "Matrix", "same shape and names; a constant column becomes all zeros")
        .param_int("ddof", 1, "sd divisor rows - ddof: 1 as MATLAB's zscore, 0 as numpy", 0, 1);
  }

  Status process(Context& ctx) override {
    const auto& in = ctx.input<data::Table>("in");
    return data::guarded(ctx, "in", [&]() -> Status {
      data::Table out{zscore_columns(in.values, ctx.param<int>("ddof")), in.columns, in.rows};
      ctx.emit("out", std::move(out));
      return {};
    });
  }
};
GROUNDED_REGISTER_NODE(ZScoreNode);

}  // namespace grounded::cluster
