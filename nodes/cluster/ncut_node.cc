// cluster.NormalizedCut: recursive two-way normalised cut (nodes/cluster/ncut.h)
// of a SimilarityMatrix (e.g. from sequence.Align) or of a square Matrix (a
// user's CSV read with io.ReadCsv, the item-name column naming the rows).
#include "engine/registry.h"
#include "nodes/cluster/ncut.h"
#include "nodes/data/cluster_types.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::cluster {

class NormalizedCutNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.NormalizedCut",
                    "Recursive normalised-cut clustering of a similarity matrix (Shi & Malik 2000)")
        .input("similarity", "Any",
               "a SimilarityMatrix (kind similarity) or a square, symmetric, non-negative Matrix; rows are items")
        .output("labels", "Labels", "cluster of each item, 0..k-1 (leaves depth-first, left first)")
        .output("tree", "NcutTree", "the recursion tree: every part, its Ncut and eigenvalue")
        .param_float("alpha", 0.995, "a split is accepted when its Ncut is below alpha", 1e-12, 1e12)
        .param_float("beta", 0.40, "a part is split again only if it holds >= beta of all items", 0.0, 1.0)
        .param_enum("diagonal", {"ignore", "keep"}, "ignore",
                    "self-similarity W_ii: ignored (as scikit-learn) or counted in the degrees");
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("similarity");
    const Eigen::MatrixXd* W = nullptr;
    std::vector<std::string> items;
    if (p.holds<data::SimilarityMatrix>()) {
      const auto& s = p.get<data::SimilarityMatrix>();
      if (s.kind != "similarity")
        return node_error(ctx, "similarity: the matrix holds " + s.kind +
                                   " values; normalised cut needs similarities (sequence.Align output: similarity)");
      W = &s.values;
      items = s.items;
    } else if (p.holds<data::Table>()) {
      const auto& t = p.get<data::Table>();
      W = &t.values;
      // A CSV with an item column names the rows; else a header row of item names.
      items = !t.rows.empty() ? t.rows : (t.columns.size() == size_t(t.values.rows()) ? t.columns : t.rows);
    } else {
      return node_error(ctx, "similarity: expects a SimilarityMatrix or a square Matrix, got " + p.type().name);
    }
    if (W->rows() != W->cols())
      return node_error(ctx, "similarity: a " + std::to_string(W->rows()) + " x " + std::to_string(W->cols()) +
                                 " matrix is not square (one row and one column per item)");
    NcutOptions options;
    options.alpha = ctx.param<double>("alpha");
    options.beta = ctx.param<double>("beta");
    options.diagonal = ctx.param<std::string>("diagonal") == "keep" ? NcutDiagonal::keep : NcutDiagonal::ignore;
    return data::guarded(ctx, "", [&]() -> Status {
      const NcutResult r = recursive_ncut(*W, options);
      data::NcutTree tree;
      tree.items = items;
      for (const NcutNode& n : r.tree)
        tree.nodes.push_back({n.items, n.parent, n.left, n.right, n.label, n.tried, n.ncut, n.lambda});
      ctx.emit("labels", data::Labels{items, r.labels});
      ctx.emit("tree", std::move(tree));
      ctx.result() = {{"items", r.labels.size()}, {"k", r.k}, {"tree_nodes", r.tree.size()}};
      return {};
    });
  }
};
GROUNDED_REGISTER_NODE(NormalizedCutNode);

}  // namespace grounded::cluster
