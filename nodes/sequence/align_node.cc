// seq.Align: all-pairs alignment of a SequenceSet (nodes/sequence/all_pairs.h,
// levenshtein.h), as costs or as similarities (similarity.h), in close().
//
// Needleman–Wunsch needs the SOM grid for its substitution cost: from input
// `model` when wired, else from parameter `grid: [rows, cols]` (sequences read
// from a file, node id = row·cols + col). With input `full` wired (a matrix
// computed earlier over a superset of the items, e.g. every trial for the
// experience curve), the result is that matrix's sub-matrix for these items,
// taken by item name without realigning.
#include <unordered_map>

#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/sequence/all_pairs.h"
#include "nodes/sequence/levenshtein.h"
#include "nodes/sequence/similarity.h"
#include "nodes/sequence/som.h"

namespace grounded::sequence {

class AlignNode : public Node {
 public:
  static Contract contract() {
    return Contract("seq.Align", "All-pairs Needleman-Wunsch (SOM grid cost) or Levenshtein alignment of sequences")
        .input("sequences", "SequenceSet", "the items to align")
        .optional_input("model", "SomModel", "SOM whose grid gives the substitution cost (else param 'grid')")
        .optional_input("full", "SimilarityMatrix",
                        "a matrix over a superset of the items, of the same output kind: take its sub-matrix")
        .output("matrix", "Matrix", "n x n, rows and columns named by item (for io.WriteCsv)")
        .output("similarity", "SimilarityMatrix", "the same matrix with item names and metadata")
        .param_enum("method", {"needleman_wunsch", "levenshtein"}, "needleman_wunsch", "alignment")
        .param_float("gap", kDefaultGap, "cost of one gap, grid units (Needleman-Wunsch; 1 = a neighbour swap)",
                     0.0)
        .param_enum("output", {"similarity", "cost"}, "similarity", "alignment costs, or similarities from them")
        .param_list("grid", ParamKind::IntList, nlohmann::json::array(),
                    "[rows, cols] of the SOM that made the sequences, when input 'model' is not wired", 1, 1e6)
        .param_enum("similarity", {"exponential", "linear"}, "exponential",
                    "cost -> similarity: exp(-c/sigma) or 1 - c, c = cost / (gap (|a| + |b|))")
        .param_float("sigma", 0.1, "width of the exponential similarity, in normalised cost units", 0.0)
        // Without a model the grid must be given: found here, not at the end of a long run.
        .check_params([](const nlohmann::json& params, const ParamCheckEnv& env) {
          std::vector<ParamProblem> out;
          const auto& grid = params.at("grid");
          const bool aligns = params.at("method") == "needleman_wunsch" && !env.wired("full");
          if (aligns && !env.wired("model") && grid.size() != 2)
            out.push_back({"grid", grid.empty() ? "needleman_wunsch needs the SOM grid: wire input 'model' or set "
                                                  "'grid: [rows, cols]'"
                                                : "expected [rows, cols], got " + std::to_string(grid.size()) + " values"});
          return out;
        });
  }

  Status process(Context& ctx) override {
    if (ctx.has("sequences")) {
      if (set_) return node_error(ctx, "input 'sequences' carried a second SequenceSet; one data set per run");
      set_ = ctx.input<data::SequenceSet>("sequences");
    }
    if (ctx.has("model")) model_ = ctx.input<SomModel>("model");
    if (ctx.has("full")) full_ = ctx.input<data::SimilarityMatrix>("full");
    return {};
  }

  Status close(Context& ctx) override {
    if (!set_) return node_error(ctx, "input 'sequences' carried no SequenceSet");
    data::SimilarityMatrix out;
    out.items = set_->items;
    out.meta = set_->meta;
    out.kind = ctx.param<std::string>("output");
    if (ctx.wired("full")) {
      GROUNDED_RETURN_IF_ERROR(take_submatrix(ctx, out));
    } else {
      GROUNDED_RETURN_IF_ERROR(align(ctx, out));
    }
    ctx.result() = {{"items", out.items.size()}, {"kind", out.kind}};
    data::Table table{out.values, out.items, out.items};
    ctx.emit("matrix", std::move(table), nullptr);
    ctx.emit("similarity", std::move(out), nullptr);
    return {};
  }

 private:
  Status align(Context& ctx, data::SimilarityMatrix& out) {
    const bool nw = ctx.param<std::string>("method") == "needleman_wunsch";
    const double gap = nw ? ctx.param<double>("gap") : 1.0;  // an edit costs 1
    AllPairsOptions o;
    o.gap = float(gap);
    // The aligner starts and joins its own threads with a fixed pair
    // partition (bit-identical on any count), so it gets the run's count.
    o.threads = std::max(1, ctx.threads());
    Grid grid;
    if (nw) {
      const auto g = ctx.param<std::vector<int>>("grid");
      if (model_) {
        grid = {model_->rows, model_->cols};
      } else if (g.size() == 2) {
        grid = {g[0], g[1]};
      } else {
        // Validation has checked the grid where 'model' is unwired: here it is wired but sent nothing.
        return node_error(ctx, "input 'model' carried no SOM, and 'grid' gives no [rows, cols] to use instead");
      }
    }
    return data::guarded(ctx, "sequences", [&]() -> Status {
      const std::span<const std::vector<int>> seqs(set_->sequences);
      const Eigen::MatrixXf cost = nw ? all_pairs_cost(seqs, grid, o) : levenshtein_all_pairs(seqs, o.threads);
      if (out.kind == "cost") {
        out.values = cost.cast<double>();
        return {};
      }
      std::vector<size_t> lengths;
      for (const auto& s : set_->sequences) lengths.push_back(s.size());
      SimilarityOptions so;
      so.kind = parse_similarity_kind(ctx.param<std::string>("similarity"));
      so.sigma = ctx.param<double>("sigma");
      out.values = similarity_matrix(cost, lengths, gap, so);
      return {};
    });
  }

  Status take_submatrix(Context& ctx, data::SimilarityMatrix& out) {
    if (!full_) return node_error(ctx, "input 'full' carried no matrix");
    if (full_->kind != out.kind)
      return node_error(ctx, "input 'full' holds " + full_->kind + " values but output is '" + out.kind + "'");
    std::unordered_map<std::string, int> index;
    for (size_t i = 0; i < full_->items.size(); ++i) index.emplace(full_->items[i], int(i));
    std::vector<int> rows;
    for (const auto& item : out.items) {
      auto it = index.find(item);
      if (it == index.end()) return node_error(ctx, "item '" + item + "' is not in input 'full'");
      rows.push_back(it->second);
    }
    return data::guarded(ctx, "full", [&]() -> Status {
      out.values = submatrix(full_->values, rows);
      return {};
    });
  }

  std::optional<data::SequenceSet> set_;
  std::optional<SomModel> model_;
  std::optional<data::SimilarityMatrix> full_;
};
GROUNDED_REGISTER_NODE(AlignNode);

}  // namespace grounded::sequence
