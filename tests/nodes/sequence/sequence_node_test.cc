// seq.SomTrain, seq.SomMap, seq.Align and io.ReadSequences through graphs.
#include "nodes/sequence/all_pairs.h"
#include "nodes/sequence/levenshtein.h"
#include "nodes/sequence/needleman_wunsch.h"
#include "nodes/sequence/similarity.h"
#include "nodes/sequence/som.h"
#include "nodes/sequence/som_model_io.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded {
namespace {

using sigtest::run;
using sigtest::temp_dir;

const char* kSequences =
    "# three sequences on a 2 x 2 grid\n"
    "a: 0 1 2 3\n"
    "b: 0, 1, 2\n"
    "3 3\n";

const std::vector<std::vector<int>> kStates{{0, 1, 2, 3}, {0, 1, 2}, {3, 3}};

TEST(AlignNode, NeedlemanWunschCostsFromAFileMatchHandWorkedValues) {
  const auto dir = temp_dir("align_cost");
  sigtest::write_file(dir / "seqs.txt", kSequences);
  const auto out = run(dir, R"(
graph: align
nodes:
  - {id: read, type: io.ReadSequences, params: {path: seqs.txt}, outputs: {sequences: s}}
  - {id: align, type: seq.Align, params: {grid: [2, 2], output: cost}, inputs: {sequences: s}, outputs: {matrix: m, similarity: sim}}
  - {id: csv, type: io.WriteCsv, params: {path: cost.csv}, inputs: {in: m}}
  - {id: j, type: io.WriteJson, inputs: {in: sim}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& sim = out.results_json["results"]["j"];
  EXPECT_EQ(sim["items"], nlohmann::json({"a", "b", "line4"}));
  EXPECT_EQ(sim["kind"], "cost");
  const Eigen::MatrixXd cost = sigtest::json_matrix(sim["values"]);
  // a vs b: drop the final 3 (one gap). a vs c = [3 3]: keep 3 = 3, substitute
  // one of 0/1/2 for the other 3 (grid distances 0->3 = sqrt 2, 1->3 = 1,
  // 2->3 = 1), gap the other two: 1 + 2 = 3. b vs c: sub 1 or 2 -> 3 (1) and
  // the other -> 3 (1), gap 0: 3.
  Eigen::MatrixXd expected(3, 3);
  expected << 0, 1, 3, 1, 0, 3, 3, 3, 0;
  EXPECT_TRUE(cost.isApprox(expected, 1e-6)) << cost;
  // Bit for bit what the library's float reference gives.
  const auto table = sequence::grid_substitution({2, 2});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(float(cost(i, j)), sequence::needleman_wunsch_cost(kStates[size_t(i)], kStates[size_t(j)], table));
  const std::string csv = sigtest::read_text(out.output_dir / "cost.csv");
  EXPECT_NE(csv.find("a,b,line4"), std::string::npos) << csv;
}

TEST(AlignNode, SimilarityAndLevenshteinEqualTheLibrary) {
  const auto dir = temp_dir("align_sim");
  sigtest::write_file(dir / "seqs.txt", kSequences);
  for (int threads : {1, 2}) {
    const auto out = run(dir, R"(
graph: align
nodes:
  - {id: read, type: io.ReadSequences, params: {path: seqs.txt}, outputs: {sequences: s}}
  - {id: nw, type: seq.Align, params: {grid: [2, 2], gap: 0.75, similarity: linear}, inputs: {sequences: s}, outputs: {similarity: nw}}
  - {id: lev, type: seq.Align, params: {method: levenshtein, output: cost}, inputs: {sequences: s}, outputs: {similarity: lev}}
  - {id: nw_json, type: io.WriteJson, inputs: {in: nw}}
  - {id: lev_json, type: io.WriteJson, inputs: {in: lev}}
)", threads);
    ASSERT_TRUE(out.ok()) << sigtest::describe(out);
    const auto& r = out.results_json["results"];
    sequence::AllPairsOptions o;
    o.gap = 0.75f;
    const Eigen::MatrixXf cost = sequence::all_pairs_cost(kStates, sequence::Grid{2, 2}, o);
    const std::vector<size_t> lengths{4, 3, 2};
    sequence::SimilarityOptions so;
    so.kind = sequence::SimilarityKind::kLinear;
    EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["nw_json"]["values"]), sequence::similarity_matrix(cost, lengths, 0.75, so)));
    Eigen::MatrixXd lev(3, 3);
    lev << 0, 1, 3, 1, 0, 3, 3, 3, 0;  // [0 1 2 3] -> [3 3]: 3 edits; [0 1 2] -> [3 3]: 3
    EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["lev_json"]["values"]), lev)) << "threads " << threads;
  }
}

TEST(AlignNode, SubMatrixOfAFullMatrixWithoutRealigning) {
  const auto dir = temp_dir("align_sub");
  sigtest::write_file(dir / "all.txt", kSequences);
  sigtest::write_file(dir / "some.txt", "line4: 3 3\na: 9 9 9\n");  // states ignored: taken from 'full'
  const auto out = run(dir, R"(
graph: sub
nodes:
  - {id: all, type: io.ReadSequences, params: {path: all.txt}, outputs: {sequences: all}}
  - {id: some, type: io.ReadSequences, params: {path: some.txt}, outputs: {sequences: some}}
  - {id: full, type: seq.Align, params: {grid: [2, 2], output: cost}, inputs: {sequences: all}, outputs: {similarity: full}}
  - {id: sub, type: seq.Align, params: {grid: [2, 2], output: cost}, inputs: {sequences: some, full: full}, outputs: {matrix: m}}
  - {id: j, type: io.WriteJson, inputs: {in: m}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& m = out.results_json["results"]["j"];
  EXPECT_EQ(m["rows"], nlohmann::json({"line4", "a"}));
  Eigen::MatrixXd expected(2, 2);
  expected << 0, 3, 3, 0;
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(m["values"]), expected));
}

TEST(SomNodes, TrainMapAndAlignEqualTheLibraryAndTheModelReloads) {
  const auto dir = temp_dir("som");
  // Three interactions of 2-D observations (rows), two clusters.
  const auto out = run(dir, R"(
graph: som
nodes:
  - id: emit
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, matrix: [[0, 0], [0.1, 0], [5, 5], [5.1, 5]]}
        - {object: cup, trial: 1, matrix: [[5, 5.2], [0, 0.1]]}
        - {object: box, trial: 0, matrix: [[0.2, 0.1], [0.1, 0.2], [4.9, 5]]}
    outputs: {matrix: cols}
  - {id: train, type: seq.SomTrain, params: {rows: 1, cols: 3, sample_fraction: 1.0, epochs: 20, seed: 11, save: som.txt}, inputs: {columns: cols}, outputs: {model: model}}
  - {id: map, type: seq.SomMap, inputs: {columns: cols, model: model}, outputs: {sequence: one, sequences: set}}
  - {id: align, type: seq.Align, params: {output: cost}, inputs: {sequences: set, model: model}, outputs: {similarity: sim}}
  - {id: model_json, type: io.WriteJson, inputs: {in: model}}
  - {id: one_json, type: io.WriteJson, params: {all: true}, inputs: {in: one}}
  - {id: set_json, type: io.WriteJson, inputs: {in: set}}
  - {id: sim_json, type: io.WriteJson, inputs: {in: sim}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  std::vector<Eigen::MatrixXd> columns(3);
  columns[0] = (Eigen::MatrixXd(4, 2) << 0, 0, 0.1, 0, 5, 5, 5.1, 5).finished().transpose();
  columns[1] = (Eigen::MatrixXd(2, 2) << 5, 5.2, 0, 0.1).finished().transpose();
  columns[2] = (Eigen::MatrixXd(3, 2) << 0.2, 0.1, 0.1, 0.2, 4.9, 5).finished().transpose();
  sequence::SomOptions o;
  o.rows = 1;
  o.cols = 3;
  o.sample_fraction = 1.0;
  o.epochs = 20;
  o.seed = 11;
  const sequence::SomModel model = sequence::train_som(std::span<const Eigen::MatrixXd>(columns), o);
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["model_json"]["weights"]), Eigen::MatrixXd(model.weights.transpose())));
  EXPECT_EQ(r["train"]["columns"], 9);

  std::vector<std::vector<int>> states;
  for (const auto& c : columns) states.push_back(sequence::map_columns(model, c));
  ASSERT_EQ(r["one_json"].size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(r["one_json"][i], nlohmann::json(states[i]));
  EXPECT_EQ(r["set_json"]["items"], nlohmann::json({"cup/0", "cup/1", "box/0"}));
  EXPECT_EQ(r["set_json"]["sequences"], nlohmann::json(states));
  // The two clusters land on different nodes.
  EXPECT_NE(states[0][0], states[0][2]);
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["sim_json"]["values"]),
            Eigen::MatrixXd(sequence::all_pairs_cost(states, sequence::Grid{1, 3}).cast<double>())));

  // The saved model is the emitted one, and a second graph can map with it.
  const auto saved = sequence::load_som_file((out.output_dir / "som.txt").string());
  EXPECT_EQ(saved.weights, model.weights);
  std::filesystem::copy_file(out.output_dir / "som.txt", dir / "som_saved.txt");
  const auto again = run(dir, R"(
graph: reuse
nodes:
  - id: emit
    type: test.sig.Emit
    params:
      packets:
        - {object: jar, trial: 2, matrix: [[5, 5], [0, 0]]}
    outputs: {matrix: cols}
  - {id: map, type: seq.SomMap, params: {model_path: som_saved.txt}, inputs: {columns: cols}, outputs: {sequences: set}}
  - {id: set_json, type: io.WriteJson, inputs: {in: set}}
)");
  ASSERT_TRUE(again.ok()) << sigtest::describe(again);
  EXPECT_EQ(again.results_json["results"]["set_json"]["items"], nlohmann::json({"jar/2"}));
  EXPECT_EQ(again.results_json["results"]["set_json"]["sequences"][0],
            nlohmann::json({states[0][2], states[0][0]}));
}

TEST(ReadSequencesNode, BadTokenIsAnErrorNamingLineAndColumn) {
  const auto dir = temp_dir("ragged");
  sigtest::write_file(dir / "bad.txt", "a: 1 2 3\nb: 4 x5 6\n");
  const auto out = run(dir, R"(
graph: bad
nodes:
  - {id: read, type: io.ReadSequences, params: {path: bad.txt}, outputs: {sequences: s}}
  - {id: j, type: io.WriteJson, inputs: {in: s}}
)");
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("node 'read' (io.ReadSequences)"), std::string::npos) << err;
  EXPECT_NE(err.find("bad.txt: line 2, column"), std::string::npos) << err;
}

TEST(AlignNode, MissingGridAndStatesOutsideTheGridAreErrors) {
  const auto dir = temp_dir("align_errors");
  sigtest::write_file(dir / "seqs.txt", kSequences);
  const auto no_grid = run(dir, R"(
graph: nogrid
nodes:
  - {id: read, type: io.ReadSequences, params: {path: seqs.txt}, outputs: {sequences: s}}
  - {id: align, type: seq.Align, inputs: {sequences: s}, outputs: {matrix: m}}
  - {id: j, type: io.WriteJson, inputs: {in: m}}
)");
  // found by validation, before anything runs
  EXPECT_NE(no_grid.diagnostics.to_string().find("param 'grid': needleman_wunsch needs the SOM grid"), std::string::npos)
      << sigtest::describe(no_grid);
  const auto small = run(dir, R"(
graph: small
nodes:
  - {id: read, type: io.ReadSequences, params: {path: seqs.txt}, outputs: {sequences: s}}
  - {id: align, type: seq.Align, params: {grid: [1, 2]}, inputs: {sequences: s}, outputs: {matrix: m}}
  - {id: j, type: io.WriteJson, inputs: {in: m}}
)");
  const std::string err = sigtest::run_error(small);
  EXPECT_NE(err.find("node 'align' (seq.Align)"), std::string::npos) << err;
  EXPECT_NE(err.find("outside"), std::string::npos) << err;
}

TEST(SomMapNode, DimensionMismatchNamesTheItem) {
  const auto dir = temp_dir("som_dim");
  const auto out = run(dir, R"(
graph: dim
nodes:
  - id: emit
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, matrix: [[0, 0], [1, 1]]}
    outputs: {matrix: cols}
  - id: emit3
    type: test.sig.Emit
    params:
      packets:
        - {object: pan, trial: 4, matrix: [[0, 0, 0]]}
    outputs: {matrix: cols3}
  - {id: train, type: seq.SomTrain, params: {rows: 1, cols: 2, sample_fraction: 1.0}, inputs: {columns: cols}, outputs: {model: model}}
  - {id: map, type: seq.SomMap, inputs: {columns: cols3, model: model}, outputs: {sequences: set}}
  - {id: j, type: io.WriteJson, inputs: {in: set}}
)");
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("node 'map' (seq.SomMap)"), std::string::npos) << err;
  EXPECT_NE(err.find("pan/4"), std::string::npos) << err;
}

}  // namespace
}  // namespace grounded
