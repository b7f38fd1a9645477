// learn.Pca, learn.Knn and learn.SparseCoding through graphs.
#include "nodes/learn/knn.h"
#include "nodes/learn/pca.h"
#include "nodes/learn/sparse_coding.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded {
namespace {

using sigtest::run;
using sigtest::temp_dir;

TEST(PcaNode, ProjectionsAndVarianceEqualTheLibrary) {
  const auto dir = temp_dir("pca");
  sigtest::write_file(dir / "samples.csv", "a,b,c\n1,2,0\n2,4,1\n3,6,0\n4,8,1\n5,10,0\n");
  sigtest::write_file(dir / "queries.csv", "a,b,c\n0,0,0\n6,12,1\n");
  const auto out = run(dir, R"(
graph: pca
nodes:
  - {id: s, type: io.ReadCsv, params: {path: samples.csv}, outputs: {table: s}}
  - {id: q, type: io.ReadCsv, params: {path: queries.csv}, outputs: {table: q}}
  - {id: pca, type: learn.Pca, params: {variance_fraction: 0.9}, inputs: {samples: s, queries: q}, outputs: {projected: p, projected_queries: pq}}
  - {id: p_json, type: io.WriteJson, inputs: {in: p}}
  - {id: pq_json, type: io.WriteJson, inputs: {in: pq}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  Eigen::MatrixXd x(5, 3);
  x << 1, 2, 0, 2, 4, 1, 3, 6, 0, 4, 8, 1, 5, 10, 0;
  Eigen::MatrixXd q(2, 3);
  q << 0, 0, 0, 6, 12, 1;
  learn::PcaOptions o;
  o.variance_fraction = 0.9;
  const auto model = learn::fit_pca(x, o);
  // (a, b) lie on a line with variance 12.5 against c's 0.3: one component explains > 90%.
  ASSERT_EQ(model.components.cols(), 1);
  EXPECT_EQ(r["pca"]["components"], 1);
  EXPECT_DOUBLE_EQ(r["pca"]["explained_variance_ratio"][0].get<double>(), model.explained_variance_ratio(0));
  EXPECT_NEAR(model.explained_variance_ratio(0), 12.5 / 12.8, 1e-9);
  EXPECT_EQ(r["p_json"]["columns"], nlohmann::json({"pc1"}));
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["p_json"]["values"]), learn::pca_transform(model, x)));
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["pq_json"]["values"]), learn::pca_transform(model, q)));
}

const char* kKnnGraph = R"(
graph: knn
nodes:
  - id: train
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, matrix: [[0, 0]]}
        - {object: cup, trial: 1, matrix: [[0, 1]]}
        - {object: box, trial: 0, matrix: [[5, 5]]}
        - {object: box, trial: 1, matrix: [[6, 5]]}
        - {object: box, trial: 2, matrix: [[5, 6]]}
    outputs: {matrix: train}
  - id: labels
    type: test.sig.Emit
    params:
      packets:
        - {labels: [1, 1, 0, 0, 1], items: [box/2, box/1, cup/0, cup/1, box/0]}
    outputs: {labels: labels}
  - id: queries
    type: test.sig.Emit
    params:
      packets:
        - {rows: [q0, q1, q2], matrix: [[0.2, 0.3], [5.5, 5.5], [3, 3]]}
    outputs: {matrix: queries}
)";

// kKnnGraph's rows as the library sees them: training rows in stream order, their labels
// matched by item, the queries.
struct KnnData {
  Eigen::MatrixXd train, queries;
  std::vector<int> labels{0, 0, 1, 1, 1};
  KnnData() : train(5, 2), queries(3, 2) {
    train << 0, 0, 0, 1, 5, 5, 6, 5, 5, 6;
    queries << 0.2, 0.3, 5.5, 5.5, 3, 3;
  }
};

TEST(KnnNode, LabelsMatchedByItemAndHandWorkedVotes) {
  const auto dir = temp_dir("knn");
  const auto out = run(dir, std::string(kKnnGraph) + R"(
  - {id: knn, type: learn.Knn, params: {k: 3}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: pred}}
  - {id: one, type: learn.Knn, params: {k: 1}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: pred1}}
  - {id: j, type: io.WriteJson, inputs: {in: pred}}
  - {id: j1, type: io.WriteJson, inputs: {in: pred1}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  // Labels by item: cup/0 -> 0, cup/1 -> 0, box/0..2 -> 1 (the Labels list is shuffled).
  // q0: cup, cup, box -> 0. q1: three boxes -> 1. q2 (3, 3): squared distances
  // 18, 13, 8, 13, 13; the three nearest are box/0 (8), then of the ties at 13
  // the lower training rows cup/1 and box/1 -> votes 1, 0, 1 -> 1.
  EXPECT_EQ(r["j"]["items"], nlohmann::json({"q0", "q1", "q2"}));
  EXPECT_EQ(r["j"]["labels"], nlohmann::json({0, 1, 1}));
  // k = 1: q2's nearest is box/0 (distance^2 8 < cup/0's 18).
  EXPECT_EQ(r["j1"]["labels"], nlohmann::json({0, 1, 1}));
  const KnnData d;
  EXPECT_EQ(r["j"]["labels"], nlohmann::json(learn::knn_predict(d.train, d.labels, d.queries, 3)));
}

TEST(SparseCodingNode, LabelsAndWeightsEqualTheLibrary) {
  const auto dir = temp_dir("sparse");
  const auto out = run(dir, std::string(kKnnGraph) + R"(
  - {id: sc, type: learn.SparseCoding, params: {bases: 2, gamma: 0.1, seed: 5, iterations: 30}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: pred, weights: w, query_weights: qw}}
  - {id: j, type: io.WriteJson, inputs: {in: pred}}
  - {id: w_json, type: io.WriteJson, inputs: {in: w}}
  - {id: qw_json, type: io.WriteJson, inputs: {in: qw}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  const KnnData d;
  learn::SparseCodingOptions o;
  o.gamma = 0.1;
  o.seed = 5;
  o.iterations = 30;
  const auto model = learn::train_sparse_coding(d.train, o);
  EXPECT_EQ(r["j"]["labels"], nlohmann::json(learn::sparse_coding_classify(model, d.labels, d.queries)));
  EXPECT_EQ(r["j"]["labels"][1], 1);
  EXPECT_EQ(r["w_json"]["rows"], nlohmann::json({"cup/0", "cup/1", "box/0", "box/1", "box/2"}));
  EXPECT_EQ(r["w_json"]["columns"], nlohmann::json({"w1", "w2"}));
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["w_json"]["values"]), model.weights));
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["qw_json"]["values"]), learn::sparse_encode(model.bases, d.queries, 0.1)));
}

// A training row of an item with no label (the view of an object that no categorisation has,
// every trial of it having been skipped): an error unless `unlabelled: skip`, which trains on
// the labelled rows alone and names the row left out.
std::string with_an_unlabelled_pot(const std::string& knn_params, const std::string& sc_params) {
  std::string g = kKnnGraph;
  const std::string last_train = "        - {object: box, trial: 2, matrix: [[5, 6]]}\n";
  g.replace(g.find(last_train), last_train.size(), last_train + "        - {object: pot, trial: 0, matrix: [[5.5, 5.5]]}\n");
  return g + "  - {id: knn, type: learn.Knn, params: {k: 3" + knn_params +
         "}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: pred}}\n"
         "  - {id: sc, type: learn.SparseCoding, params: {bases: 2, gamma: 0.1, seed: 5, iterations: 30" + sc_params +
         "}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: sc_pred, weights: w}}\n"
         "  - {id: j, type: io.WriteJson, inputs: {in: pred}}\n"
         "  - {id: w_json, type: io.WriteJson, inputs: {in: w}}\n";
}

TEST(LearnNodes, AnUnlabelledTrainingRowIsAnErrorUnlessSkipped) {
  const auto strict = run(temp_dir("learn_unlabelled_error"), with_an_unlabelled_pot("", ""));
  EXPECT_NE(sigtest::run_error(strict).find("labels: no label for training row 'pot/0'"), std::string::npos)
      << sigtest::describe(strict);

  const auto out = run(temp_dir("learn_unlabelled_skip"),
                       with_an_unlabelled_pot(", unlabelled: skip", ", unlabelled: skip"));
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  EXPECT_EQ(r["knn"]["left_out"], nlohmann::json({"pot/0"}));
  EXPECT_EQ(r["sc"]["left_out"], nlohmann::json({"pot/0"}));
  // The same answers as without the pot, and the bases learnt from the labelled rows alone.
  const KnnData d;
  EXPECT_EQ(r["j"]["labels"], nlohmann::json(learn::knn_predict(d.train, d.labels, d.queries, 3)));
  EXPECT_EQ(r["w_json"]["rows"], nlohmann::json({"cup/0", "cup/1", "box/0", "box/1", "box/2"}));
}

TEST(LearnNodes, SkippingLeavesAtLeastOneLabelledRow) {
  const auto dir = temp_dir("learn_none_labelled");
  const auto out = run(dir, R"(
graph: none
nodes:
  - id: train
    type: test.sig.Emit
    params: {packets: [{object: pot, trial: 0, matrix: [[0, 0]]}]}
    outputs: {matrix: train}
  - id: labels
    type: test.sig.Emit
    params: {packets: [{labels: [1], items: [box]}]}
    outputs: {labels: labels}
  - {id: knn, type: learn.Knn, params: {k: 1, unlabelled: skip}, inputs: {train: train, train_labels: labels, queries: train}, outputs: {labels: pred}}
  - {id: j, type: io.WriteJson, inputs: {in: pred}}
)");
  EXPECT_NE(sigtest::run_error(out).find("labels: none of the 1 training rows has a label"), std::string::npos)
      << sigtest::describe(out);
}

// Two training rows for k = 3 (chapter 5 on two objects): an error that says what to set, or
// with `fewer_rows: all` both vote, as k = 2 would, and the result says so.
TEST(LearnNodes, FewerTrainingRowsThanKIsAnErrorUnlessAllVote) {
  auto graph = [](const std::string& knn_params) {
    return R"(
graph: two_rows
nodes:
  - id: train
    type: test.sig.Emit
    params: {packets: [{object: cup, trial: 0, matrix: [[0, 0]]}, {object: box, trial: 0, matrix: [[4, 4]]}]}
    outputs: {matrix: train}
  - id: labels
    type: test.sig.Emit
    params: {packets: [{labels: [0, 1], items: [cup, box]}]}
    outputs: {labels: labels}
  - id: queries
    type: test.sig.Emit
    params: {packets: [{object: mug, trial: 0, matrix: [[1, 1]]}, {object: crate, trial: 0, matrix: [[3, 3.5]]}]}
    outputs: {matrix: queries}
  - {id: knn, type: learn.Knn, params: {k: 3, ties: nearest)" +
           knn_params + R"(}, inputs: {train: train, train_labels: labels, queries: queries}, outputs: {labels: pred}}
  - {id: j, type: io.WriteJson, inputs: {in: pred}}
)";
  };
  const auto strict = run(temp_dir("learn_knn_fewer_error"), graph(""));
  EXPECT_NE(sigtest::run_error(strict).find("k = 3 but only 2 training rows (fewer_rows: all lets them all vote)"),
            std::string::npos)
      << sigtest::describe(strict);

  const auto all = run(temp_dir("learn_knn_fewer_all"), graph(", fewer_rows: all"));
  ASSERT_TRUE(all.ok()) << sigtest::describe(all);
  const auto& r = all.results_json["results"];
  EXPECT_EQ(r["knn"]["k"], 2);
  // One vote each: the nearest neighbour's label wins.
  EXPECT_EQ(r["j"]["labels"], nlohmann::json({0, 1}));
  const Eigen::MatrixXd train{{0, 0}, {4, 4}}, queries{{1, 1}, {3, 3.5}};
  const std::vector<int> labels{0, 1};
  EXPECT_EQ(r["j"]["labels"], nlohmann::json(learn::knn_predict(train, labels, queries, 2, learn::KnnTies::nearest)));
}

TEST(LearnNodes, ShapeAndLabelMismatchesAreErrors) {
  const auto dir = temp_dir("learn_bad");
  sigtest::write_file(dir / "train.csv", "a,b\n0,0\n1,1\n2,2\n");
  sigtest::write_file(dir / "labels.csv", "label\n0\n1\n");
  sigtest::write_file(dir / "wide.csv", "a,b,c\n0,0,0\n");
  const auto few = run(dir, R"(
graph: few
nodes:
  - {id: t, type: io.ReadCsv, params: {path: train.csv}, outputs: {table: t}}
  - {id: l, type: io.ReadCsv, params: {path: labels.csv}, outputs: {table: l}}
  - {id: q, type: io.ReadCsv, params: {path: train.csv}, outputs: {table: q}}
  - {id: knn, type: learn.Knn, inputs: {train: t, train_labels: l, queries: q}, outputs: {labels: p}}
  - {id: j, type: io.WriteJson, inputs: {in: p}}
)");
  EXPECT_NE(sigtest::run_error(few).find("labels: 2 labels for 3 training rows"), std::string::npos)
      << sigtest::describe(few);
  const auto wide = run(dir, R"(
graph: wide
nodes:
  - {id: t, type: io.ReadCsv, params: {path: train.csv}, outputs: {table: t}}
  - {id: q, type: io.ReadCsv, params: {path: wide.csv}, outputs: {table: q}}
  - {id: pca, type: learn.Pca, inputs: {samples: t, queries: q}, outputs: {projected: p}}
  - {id: j, type: io.WriteJson, inputs: {in: p}}
)");
  const std::string err = sigtest::run_error(wide);
  EXPECT_NE(err.find("node 'pca' (learn.Pca)"), std::string::npos) << err;
  EXPECT_NE(err.find("queries: "), std::string::npos) << err;
}

}  // namespace
}  // namespace grounded
