// learn.Knn: k-nearest-neighbour labels of the `queries` rows from the
// labelled `train` rows (nodes/learn/knn.h), at end of stream.
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/learn/knn.h"

namespace grounded::learn {

class KnnNode : public Node {
 public:
  static Contract contract() {
    return data::with_unlabelled_param(Contract("learn.Knn", "k-NN classification (Euclidean; equal distances: lower training row first)")
        .input("train", "Matrix", "training rows; packets are stacked")
        .input("train_labels", "Any", "a label per training row: Labels (matched by item) or a one-column Matrix")
        .input("queries", "Matrix", "rows to classify")
        .output("labels", "Labels", "predicted label per query row, items named as the queries")
        .param_int("k", 3, "neighbours that vote", 1, 1e9)
        .param_enum("ties", {"smallest", "nearest"}, "smallest",
                    "equal votes: smallest = the smallest label (sklearn); nearest = the tied label whose neighbour "
                    "is nearest, for labels without an order such as a clustering's categories (nodes/learn/knn.h)")
        .param_enum("fewer_rows", {"error", "all"}, "error",
                    "fewer training rows than k: error, or let all of them vote (a note says so; the node's result "
                    "`k` is the neighbours that voted): e.g. a quick run on two objects"));
  }

  Status process(Context& ctx) override {
    const std::string err = in_.add(ctx);
    return err.empty() ? Status() : node_error(ctx, err);
  }

  Status close(Context& ctx) override {
    if (!in_.complete()) return node_error(ctx, "no training rows or no query rows arrived");
    return data::guarded(ctx, "", [&]() -> Status {
      const data::LabelledRows::Training train = data::labelled_training(ctx, in_);
      const int k = neighbours(ctx, int(train.values.rows()));
      ctx.result()["k"] = k;
      ctx.emit("labels",
               data::Labels{in_.queries.names(),
                            knn_predict(train.values, train.labels, in_.queries.values(), k,
                                        ctx.param<std::string>("ties") == "nearest" ? KnnTies::nearest
                                                                                    : KnnTies::smallest_label)},
               nullptr);
      return {};
    });
  }

 private:
  // k as the params say, or the training rows where they are fewer and `fewer_rows: all`.
  static int neighbours(Context& ctx, int rows) {
    const int k = ctx.param<int>("k");
    if (rows >= k || rows < 1) return k;  // knn_predict judges an empty training set
    if (ctx.param<std::string>("fewer_rows") != "all")
      throw std::invalid_argument("k = " + std::to_string(k) + " but only " + std::to_string(rows) +
                                  " training rows (fewer_rows: all lets them all vote)");
    ctx.note("k = " + std::to_string(k) + " but only " + std::to_string(rows) + " training rows: all " +
             std::to_string(rows) + " vote");
    return rows;
  }

  data::LabelledRows in_;
};
GROUNDED_REGISTER_NODE(KnnNode);

}  // namespace grounded::learn
