// cluster.XMeans: X-means over the rows of a Matrix (nodes/cluster/xmeans.h).
#include "engine/registry.h"
#include "nodes/cluster/xmeans.h"
#include "nodes/data/table.h"

namespace grounded::cluster {

class XMeansNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.XMeans", "X-means clustering of the rows of a matrix (Pelleg & Moore 2000)")
        .input("points", "Matrix", "rows are items, columns features")
        .output("labels", "Labels", "cluster of each row, 0..k-1, items named as the rows")
        .param_int("k_min", 1, "clusters to start from (K_min)", 1, 100000)
        .param_int("k_max", 20, "upper bound on clusters (K_max)", 1, 100000)
        .param_enum("bic", {"pelleg_moore", "pyclustering"}, "pelleg_moore",
                    "BIC: corrected Pelleg-Moore (best global model) or pyclustering's per-cluster variant")
        .param_int("split_tries", 1,
                   "2-means runs per split test (fresh k-means++ seeds), the best BIC's children tested; 1: the "
                   "paper's single run, whose local optimum can refuse a split that another run keeps",
                   1, 1000)
        .param_int("seed", -1, "k-means++ seed; -1 derives it from the graph seed and node id", -1, 9.0e18)
        .check_not_below("k_max", "k_min");
  }

  Status process(Context& ctx) override {
    const auto& table = ctx.input<data::Table>("points");
    XMeansOptions options;
    options.k_min = ctx.param<int>("k_min");
    options.k_max = ctx.param<int>("k_max");
    options.split_tries = ctx.param<int>("split_tries");
    options.bic = ctx.param<std::string>("bic") == "pyclustering" ? BicVariant::pyclustering : BicVariant::pelleg_moore;
    const int64_t seed = ctx.param<int64_t>("seed");
    options.seed = seed >= 0 ? uint64_t(seed) : ctx.seed();
    const XMeansResult r = xmeans(table.values, options);
    ctx.emit("labels", data::Labels{table.rows, r.labels});
    ctx.result() = {{"k", r.k}, {"bic", r.bic}, {"sse", r.sse}};
    return {};
  }
};
GROUNDED_REGISTER_NODE(XMeansNode);

}  // namespace grounded::cluster
