// cluster.NormalizedCut through a graph: a user's square CSV in, labels and
// the recursion tree out; bad matrices and ground truth refused.
#include <gtest/gtest.h>

#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded {
namespace {

using testing::failure_text;
using testing::results;
using testing::run_graph;

// Two cliques {a,b,c} and {d,e,f} (weight 1), joined by 0.01 everywhere.
const char* kTwoBlocks =
    "item,a,b,c,d,e,f\n"
    "a,0,1,1,0.01,0.01,0.01\n"
    "b,1,0,1,0.01,0.01,0.01\n"
    "c,1,1,0,0.01,0.01,0.01\n"
    "d,0.01,0.01,0.01,0,1,1\n"
    "e,0.01,0.01,0.01,1,0,1\n"
    "f,0.01,0.01,0.01,1,1,0\n";

std::string graph(const std::string& params = "{}") {
  return R"(
graph: ncut
nodes:
  - {id: read, type: io.ReadCsv, params: {path: w.csv}, outputs: {table: w}}
  - {id: ncut, type: cluster.NormalizedCut, params: )" +
         params + R"(, inputs: {similarity: w}, outputs: {labels: labels, tree: tree}}
  - {id: labels, type: io.WriteJson, inputs: {in: labels}}
  - {id: tree, type: io.WriteJson, inputs: {in: tree}}
)";
}

TEST(NormalizedCutNode, SplitsTwoBlocksAndReportsTheTree) {
  const auto out = run_graph("ncut_blocks", graph(), {{"w.csv", kTwoBlocks}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["labels"], nlohmann::json::parse(R"({"items":["a","b","c","d","e","f"],"labels":[0,0,0,1,1,1]})"));
  EXPECT_EQ(r["ncut"], nlohmann::json::parse(R"({"items":6,"k":2,"tree_nodes":3})"));
  const auto& nodes = r["tree"]["nodes"];
  ASSERT_EQ(nodes.size(), 3u);
  // Root: cut = 9 * 0.01, assoc(A, V) = assoc(B, V) = 6 + 0.09, Ncut = 2 * 0.09 / 6.09.
  EXPECT_EQ(nodes[0]["size"], 6);
  EXPECT_EQ(nodes[0]["children"], nlohmann::json::parse("[1,2]"));
  EXPECT_NEAR(nodes[0]["ncut"].get<double>(), 2 * 0.09 / 6.09, 1e-9);
  // Each clique holds 3 >= 0.4 * 6 items, so a split is tried; any cut of a
  // triangle of equal weights has Ncut = 2/2 + 2/4 = 1.5 > alpha: leaves.
  for (int leaf : {1, 2}) {
    EXPECT_EQ(nodes[leaf]["tried"], true);
    EXPECT_EQ(nodes[leaf]["parent"], 0);
    EXPECT_EQ(nodes[leaf]["label"], leaf - 1);
    EXPECT_FALSE(nodes[leaf].contains("children"));
    if (!nodes[leaf]["ncut"].is_null()) {
      EXPECT_NEAR(nodes[leaf]["ncut"].get<double>(), 1.5, 1e-9);
    }
  }
  EXPECT_EQ(nodes[1]["items"], nlohmann::json::parse(R"(["a","b","c"])"));
  EXPECT_EQ(nodes[2]["items"], nlohmann::json::parse(R"(["d","e","f"])"));
}

TEST(NormalizedCutNode, AlphaBelowTheCutKeepsOneCluster) {
  const auto out = run_graph("ncut_alpha", graph("{alpha: 0.01}"), {{"w.csv", kTwoBlocks}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  EXPECT_EQ(results(out)["labels"]["labels"], nlohmann::json::parse("[0,0,0,0,0,0]"));
  EXPECT_EQ(results(out)["tree"]["nodes"].size(), 1u);
}

TEST(NormalizedCutNode, RefusesANonSquareMatrix) {
  const auto out = run_graph("ncut_nonsquare", graph(), {{"w.csv", "item,a,b,c\na,0,1,1\nb,1,0,1\n"}});
  ASSERT_TRUE(out.diagnostics.ok()) << out.diagnostics.to_string();
  EXPECT_NE(failure_text(out).find("node 'ncut' (cluster.NormalizedCut) at t=0 ns: similarity: a 2 x 3 matrix is not "
                                   "square"),
            std::string::npos)
      << failure_text(out);
}

TEST(NormalizedCutNode, NamesTheNegativeCell) {
  const auto out = run_graph("ncut_negative", graph(), {{"w.csv", "item,a,b\na,0,-1\nb,-1,0\n"}});
  EXPECT_NE(failure_text(out).find("similarity: negative value at row 0, column 1"), std::string::npos)
      << failure_text(out);
}

TEST(NormalizedCutNode, GroundTruthIsRefusedByValidation) {
  testing::expect_truth_refused("ncut_truth", "cluster.NormalizedCut", "similarity");
}

}  // namespace
}  // namespace grounded
