// learn.SparseCoding: learns sparse-coding bases on the `train` rows (Lee et
// al. 2007, nodes/learn/sparse_coding.h) and labels each `queries` row by the
// training row nearest in weight space (thesis §4.2.6), at end of stream.
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/learn/sparse_coding.h"

namespace grounded::learn {

class SparseCodingNode : public Node {
 public:
  static Contract contract() {
    return data::with_unlabelled_param(Contract("learn.SparseCoding",
                    "Sparse coding (feature-sign search + Lagrange-dual bases), then 1-NN on the weights")
        .input("train", "Matrix", "training rows (e.g. flattened depth images); packets are stacked")
        .input("train_labels", "Any", "a label per training row: Labels (matched by item) or a one-column Matrix")
        .input("queries", "Matrix", "rows to classify")
        .output("labels", "Labels", "label of the nearest training row in weight space, per query")
        .output("weights", "Matrix", "sparse weights of the training rows, columns w1..wn")
        .output("query_weights", "Matrix", "sparse weights of the query rows")
        .param_int("bases", 2, "number of basis vectors n (thesis: 2)", 1, 1e6)
        .param_float("gamma", 0.4, "L1 weight gamma (see gamma_scale)", 0.0)
        .param_enum("gamma_scale", {"absolute", "data_sd"}, "absolute",
                    "absolute: gamma is in the rows' own units; data_sd: gamma is for rows of unit s.d. (as "
                    "Lee et al.'s demo data), the weight applied is gamma x the training rows' s.d., so the codes "
                    "do not depend on the rows' units")
        .param_float("basis_norm", 1.0, "bound c on each squared basis norm", 0.0)
        .param_int("iterations", 100, "alternations of the weight and basis steps", 1, 1e6)
        .param_int("seed", -1, "initial bases; -1 derives it from the graph seed", -1, 9.0e18));
  }

  Status process(Context& ctx) override {
    const std::string err = in_.add(ctx);
    return err.empty() ? Status() : node_error(ctx, err);
  }

  Status close(Context& ctx) override {
    if (!in_.complete()) return node_error(ctx, "no training rows or no query rows arrived");
    SparseCodingOptions o;
    o.bases = ctx.param<int>("bases");
    o.gamma = ctx.param<double>("gamma");
    o.gamma_scale = ctx.param<std::string>("gamma_scale") == "data_sd" ? GammaScale::DataSd : GammaScale::Absolute;
    o.basis_norm = ctx.param<double>("basis_norm");
    o.iterations = ctx.param<int>("iterations");
    o.seed = data::seed_param(ctx);
    return data::guarded(ctx, "", [&]() -> Status {
      const data::LabelledRows::Training train = data::labelled_training(ctx, in_);
      const SparseCodingModel model = train_sparse_coding(train.values, o);
      std::vector<std::string> columns;
      for (int k = 0; k < o.bases; ++k) columns.push_back("w" + std::to_string(k + 1));
      const Eigen::MatrixXd qw = sparse_encode(model.bases, in_.queries.values(), model.l1_weight);
      ctx.result()["objective"] = model.objective;
      ctx.result()["l1_weight"] = model.l1_weight;
      ctx.result()["iterations"] = model.iterations;
      ctx.emit("labels",
               data::Labels{in_.queries.names(),
                            sparse_coding_classify(model, train.labels, in_.queries.values())},
               nullptr);
      ctx.emit("weights", data::Table{model.weights, columns, train.names}, nullptr);
      ctx.emit("query_weights", data::Table{qw, columns, in_.queries.names()}, nullptr);
      return {};
    });
  }

 private:
  data::LabelledRows in_;
};
GROUNDED_REGISTER_NODE(SparseCodingNode);

}  // namespace grounded::learn
