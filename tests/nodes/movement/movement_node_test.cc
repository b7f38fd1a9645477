// movement.Detect, movement.CoMovement and movement.DependencyGraphs through graphs.
#include "nodes/movement/co_movement.h"
#include "nodes/movement/dependency_graphs.h"
#include "nodes/movement/detect.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded {
namespace {

using sigtest::run;
using sigtest::temp_dir;

// Block pushed right from frame 3 on, object carried along from frame 4.
const char* kTracks = R"(
graph: move
nodes:
  - id: emit
    type: test.sig.Emit
    params:
      packets:
        - object: cup
          trial: 0
          track:
            block: [[0, 0], [0, 0], [0, 0], [20, 0], [40, 0], [60, 0], [80, 0], [80, 0]]
            object: [[100, 0], [100, 0], [100, 0], [100, 0], [130, 0], [160, 0], [190, 0], [190, 0]]
        - object: cup
          trial: 1
          track:
            block: [[0, 0], [15, 0], [30, 0], [45, 0], [60, 0], [75, 0], [90, 0], [105, 0]]
            object: [[50, 50], [50, 50], [50, 50], [50, 50], [50, 50], [50, 50], [50, 50], [50, 50]]
    outputs: {track: tracks}
  - {id: detect, type: movement.Detect, params: {delta: 10, width: 3}, inputs: {track: tracks}, outputs: {movement: mv}}
  - {id: co, type: movement.CoMovement, params: {delta: 10, width: 3}, inputs: {track: tracks}, outputs: {features: f}}
  - {id: mv_json, type: io.WriteJson, params: {all: true}, inputs: {in: mv}}
  - {id: f_csv, type: io.WriteCsv, params: {path: f.csv}, inputs: {in: f}}
  - {id: f_json, type: io.WriteJson, inputs: {in: f}}
)";

TEST(MovementNodes, DetectAndCoMovementEqualTheLibraryAndHandValues) {
  const auto dir = temp_dir("detect");
  const auto out = run(dir, kTracks);
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  ASSERT_EQ(r["mv_json"].size(), 2u);
  EXPECT_EQ(r["mv_json"][0]["rows"], nlohmann::json({"block", "object"}));
  // Raw block: frames 3..6 move; object: 4..6. A 3-frame majority filter keeps
  // runs of 2 or more; the ends: frame 7's window {6, 7} ties -> still.
  Eigen::MatrixXd expected0(2, 8);
  expected0 << 0, 0, 0, 1, 1, 1, 1, 0,  //
      0, 0, 0, 0, 1, 1, 1, 0;
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["mv_json"][0]["values"]), expected0));
  Eigen::MatrixXd expected1(2, 8);
  expected1 << 0, 1, 1, 1, 1, 1, 1, 1,  //
      0, 0, 0, 0, 0, 0, 0, 0;
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["mv_json"][1]["values"]), expected1));

  // f1 = 3 shared moving frames / 3 object frames; f2 = |(90,0) - (80,0)| = 10.
  // Trial 1: the object never moves, f1 = 0; f2 = |0 - 105| = 105.
  const auto& f = r["f_json"];
  EXPECT_EQ(f["rows"], nlohmann::json({"cup/0", "cup/1"}));
  EXPECT_EQ(f["columns"], nlohmann::json({"f1", "f2"}));
  Eigen::MatrixXd expected_f(2, 2);
  expected_f << 1.0, 10.0, 0.0, 105.0;
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(f["values"]), expected_f));
  EXPECT_NE(sigtest::read_text(out.output_dir / "f.csv").find("cup/0"), std::string::npos);
}

TEST(MovementNodes, DetectReadsATrackCsvWithFeatureColumns) {
  const auto dir = temp_dir("detect_csv");
  sigtest::write_file(dir / "track.csv",
                      "hand_x,hand_y,block_x,block_y\n0,0,5,5\n0,0,5,5\n30,0,5,5\n60,0,5,5\n90,0,5,5\n");
  const auto out = run(dir, R"(
graph: csv
nodes:
  - {id: read, type: io.ReadCsv, params: {path: track.csv}, outputs: {table: t}}
  - {id: detect, type: movement.Detect, params: {delta: 10, width: 1}, inputs: {track: t}, outputs: {movement: mv}}
  - {id: j, type: io.WriteJson, inputs: {in: mv}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& mv = out.results_json["results"]["j"];
  EXPECT_EQ(mv["rows"], nlohmann::json({"hand", "block"}));
  Eigen::MatrixXd expected(2, 5);
  expected << 0, 0, 1, 1, 1, 0, 0, 0, 0, 0;
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(mv["values"]), expected));
}

// Frames x [hand, block, object]: hand and block move together in blocks of
// 5 frames; the object never moves (a zero margin: never an edge).
std::string dependency_csv(int frames) {
  std::string text = "hand,block,object\n";
  for (int t = 0; t < frames; ++t) {
    const int v = (t / 5) % 2;
    text += std::to_string(v) + "," + std::to_string(v) + ",0\n";
  }
  return text;
}

TEST(DependencyGraphsNode, EdgesCountsCodesAndStringsEqualTheLibrary) {
  const auto dir = temp_dir("dependency");
  sigtest::write_file(dir / "movement.csv", dependency_csv(30));
  const auto out = run(dir, R"(
graph: dep
nodes:
  - {id: read, type: io.ReadCsv, params: {path: movement.csv}, outputs: {table: m}}
  - {id: dep, type: movement.DependencyGraphs, params: {window: 10, alpha: 0.05}, inputs: {movement: m}, outputs: {edges: e, counts: c, codes: k, sequences: s}}
  - {id: e_csv, type: io.WriteCsv, params: {path: edges.csv}, inputs: {in: e}}
  - {id: e_json, type: io.WriteJson, inputs: {in: e}}
  - {id: c_json, type: io.WriteJson, inputs: {in: c}}
  - {id: k_json, type: io.WriteJson, inputs: {in: k}}
  - {id: lev, type: seq.Align, params: {method: levenshtein, output: cost}, inputs: {sequences: s}, outputs: {matrix: d}}
  - {id: d_json, type: io.WriteJson, inputs: {in: d}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];
  Eigen::MatrixXd frames(30, 3);
  for (int t = 0; t < 30; ++t) frames.row(t) << (t / 5) % 2, (t / 5) % 2, 0;
  movement::DependencyOptions o;
  o.window = 10;
  const auto g = movement::dependency_graphs(frames, o);
  ASSERT_EQ(g.edges.rows(), 21);
  EXPECT_EQ(r["e_json"]["columns"], nlohmann::json({"hand-block", "hand-object", "block-object"}));
  EXPECT_TRUE(sigtest::same(sigtest::json_matrix(r["e_json"]["values"]), Eigen::MatrixXd(g.edges.cast<double>())));
  EXPECT_EQ(r["k_json"], nlohmann::json(std::vector<int>(g.codes.begin(), g.codes.end())));
  EXPECT_EQ(r["dep"]["strings"]["item0"], g.string);
  // Window 0 holds five 0s and five 1s on hand and block: table [[5,0],[0,5]],
  // G = 20 ln 2, p = erfc(sqrt(10 ln 2)) = 1.9e-4 -> edge; object: no edge.
  EXPECT_EQ(r["e_json"]["values"][0], nlohmann::json({1.0, 0.0, 0.0}));
  EXPECT_EQ(r["c_json"]["values"][0], nlohmann::json({1.0}));
  EXPECT_EQ(r["k_json"][0], 4);
  EXPECT_EQ(g.string[0], '4');
  EXPECT_EQ(r["d_json"]["values"], nlohmann::json::parse("[[0.0]]"));
  const std::string csv = sigtest::read_text(out.output_dir / "edges.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "hand-block,hand-object,block-object");
}

TEST(DependencyGraphsNode, TakesTheMovementSequenceOfDetect) {
  const auto dir = temp_dir("dependency_chain");
  const auto out = run(dir, std::string(kTracks) + R"(
  - {id: dep, type: movement.DependencyGraphs, params: {window: 4}, inputs: {movement: mv}, outputs: {edges: e, sequences: s}}
  - {id: s_json, type: io.WriteJson, inputs: {in: s}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& s = out.results_json["results"]["s_json"];
  EXPECT_EQ(s["items"], nlohmann::json({"cup/0", "cup/1"}));
  Eigen::MatrixXd m0(8, 2);
  m0 << 0, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1, 1, 1, 0, 0;
  movement::DependencyOptions o;
  o.window = 4;
  const auto g = movement::dependency_graphs(m0, o);
  EXPECT_EQ(s["sequences"][0], nlohmann::json(std::vector<int>(g.codes.begin(), g.codes.end())));
  EXPECT_EQ(s["sequences"][0].size(), 5u);
}

TEST(DependencyGraphsNode, NonBinaryValueIsAnErrorNamingRowAndColumn) {
  const auto dir = temp_dir("dependency_bad");
  sigtest::write_file(dir / "movement.csv", "a,b\n0,1\n1,0.5\n0,0\n");
  const auto out = run(dir, R"(
graph: bad
nodes:
  - {id: read, type: io.ReadCsv, params: {path: movement.csv}, outputs: {table: m}}
  - {id: dep, type: movement.DependencyGraphs, params: {window: 2}, inputs: {movement: m}, outputs: {edges: e}}
  - {id: j, type: io.WriteJson, inputs: {in: e}}
)");
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("node 'dep' (movement.DependencyGraphs)"), std::string::npos) << err;
  EXPECT_NE(err.find("row 1"), std::string::npos) << err;
  EXPECT_NE(err.find("column 1"), std::string::npos) << err;
}

TEST(MovementNodes, WrongInputTypeAndMissingFeatureAreErrors) {
  const auto dir = temp_dir("movement_bad");
  const auto out = run(dir, R"(
graph: bad
nodes:
  - id: emit
    type: test.sig.Emit
    params: {packets: [{labels: [1, 2]}]}
    outputs: {labels: l}
  - {id: detect, type: movement.Detect, inputs: {track: l}, outputs: {movement: mv}}
  - {id: j, type: io.WriteJson, inputs: {in: mv}}
)");
  EXPECT_NE(sigtest::run_error(out).find("expects a Track or a Matrix, got Labels"), std::string::npos)
      << sigtest::describe(out);
  const auto missing = run(dir, R"(
graph: missing
nodes:
  - id: emit
    type: test.sig.Emit
    params: {packets: [{object: pot, trial: 3, track: {block: [[0, 0], [1, 1]], hand: [[0, 0], [1, 1]]}}]}
    outputs: {track: t}
  - {id: co, type: movement.CoMovement, inputs: {track: t}, outputs: {features: f}}
  - {id: j, type: io.WriteJson, inputs: {in: f}}
)");
  EXPECT_NE(sigtest::run_error(missing).find("pot/3: the track has no feature 'object' (features: block, hand)"),
            std::string::npos)
      << sigtest::describe(missing);
}

}  // namespace
}  // namespace grounded
