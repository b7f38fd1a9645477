// movement.DependencyGraphs: the sequence of movement dependency graphs of
// each input (nodes/movement/dependency_graphs.h): per window, one 0/1 edge
// per feature pair, the edge count and the 3-bit (or wider) code. The codes
// of all inputs are also collected into a SequenceSet (for seq.Align with
// method: levenshtein) and the strings go to results.json.
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/movement/dependency_graphs.h"

namespace grounded::movement {

class DependencyGraphsNode : public Node {
 public:
  static Contract contract() {
    return Contract("movement.DependencyGraphs",
                    "Windowed G-test dependency graphs between binary movement signals (one graph per window)")
        .input("movement", "Any",
               "a 0/1 Matrix, frames x features (e.g. io.ReadCsv), or a MovementSequence (features x frames)")
        .output("edges", "Matrix", "one row per window, one 0/1 column per pair (0,1), (0,2), (1,2), ...")
        .output("counts", "Matrix", "one row per window: its number of edges")
        .output("codes", "StateSequence", "per window the code sum_k e_k 2^(P-1-k), first pair most significant")
        .output("sequences", "SequenceSet", "the codes of every input, items <object>/<trial>, at end of stream")
        .param_int("window", 45, "window length in frames (thesis: 3 s at 15 fps)", 2, 1e9)
        .param_float("alpha", 0.05, "G-test significance level: an edge when p < alpha", 0.0, 1.0);
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("movement");
    Eigen::MatrixXd frames;
    std::vector<std::string> names;
    if (p.holds<data::Table>()) {
      frames = p.get<data::Table>().values;
      names = p.get<data::Table>().columns;
    } else if (p.holds<data::MovementSequence>()) {
      frames = p.get<data::MovementSequence>().values.transpose();
      names = p.get<data::MovementSequence>().rows;
    } else {
      return node_error(ctx, "input 'movement' expects a Matrix or a MovementSequence, got " + p.type().name);
    }
    const std::string item = data::item_name(p.meta(), set_.items.size());
    DependencyOptions o;
    o.window = ctx.param<int>("window");
    o.alpha = ctx.param<double>("alpha");
    return data::guarded(ctx, item, [&]() -> Status {
      const DependencyGraphs g = dependency_graphs(frames, o);
      data::Table edges, counts;
      edges.values = g.edges.cast<double>();
      counts.values.resize(g.edges.rows(), 1);
      for (size_t w = 0; w < g.edge_counts.size(); ++w) counts.values(Eigen::Index(w), 0) = g.edge_counts[w];
      counts.columns = {"edges"};
      for (const auto& [a, b] : g.pairs)
        edges.columns.push_back(names.empty() ? std::to_string(a) + "-" + std::to_string(b)
                                              : names[size_t(a)] + "-" + names[size_t(b)]);
      std::vector<int> codes(g.codes.begin(), g.codes.end());
      set_.items.push_back(item);
      set_.meta.push_back(p.meta());
      set_.sequences.push_back(codes);
      ctx.result()["strings"][item] = g.string;
      ctx.emit("edges", std::move(edges));
      ctx.emit("counts", std::move(counts));
      ctx.emit("codes", data::StateSequence{std::move(codes)});
      return {};
    });
  }

  Status close(Context& ctx) override {
    ctx.emit("sequences", std::move(set_), nullptr);
    return {};
  }

 private:
  data::SequenceSet set_;
};
GROUNDED_REGISTER_NODE(DependencyGraphsNode);

}  // namespace grounded::movement
