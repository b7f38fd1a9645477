// cluster.Consensus through a graph, from a user's CSV of labellings (items x
// labellings, negative = missing).
#include <gtest/gtest.h>

#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded {
namespace {

using testing::failure_text;
using testing::results;
using testing::run_graph;

std::string graph(const std::string& params) {
  return R"(
graph: consensus
nodes:
  - {id: read, type: io.ReadCsv, params: {path: labelings.csv}, outputs: {table: labelings}}
  - {id: consensus, type: cluster.Consensus, params: )" +
         params + R"(, inputs: {labelings: labelings}, outputs: {labels: labels, anmi: anmi, method: method}}
  - {id: labels, type: io.WriteJson, inputs: {in: labels}}
  - {id: method, type: io.WriteJson, inputs: {in: method}}
  - {id: anmi, type: io.WriteJson, inputs: {in: anmi}}
)";
}

// Three labellings that agree up to renaming; the third misses item c.
const char* kAgreeing =
    "item,audio,vision,touch\n"
    "a,0,1,0\nb,0,1,0\nc,0,1,-1\nd,1,0,1\ne,1,0,1\nf,1,0,1\n";

// Labellings that put every item in one cluster (chapter 5's grasp and move: IG 0) say nothing
// about a split; counted, they made the one-cluster consensus win (NMI of two constant
// labellings is 1). They are left out unless every labelling is one.
const char* kMostlyConstant =
    "item,grasp,move,flip,shake,drop\n"
    "a,0,0,0,1,0\nb,0,0,0,1,0\nc,0,0,0,1,0\nd,0,0,1,0,0\ne,0,0,1,0,0\nf,0,0,1,0,0\n";

TEST(ConsensusNode, OneClusterLabellingsAreLeftOut) {
  const auto out = run_graph("consensus_constant", graph("{k_min: 2, k_max: 3, seed: 3}"),
                             {{"labelings.csv", kMostlyConstant}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["labels"]["labels"], nlohmann::json::parse("[0,0,0,1,1,1]"));
  EXPECT_EQ(r["consensus"]["labelings"], 2);
  EXPECT_EQ(r["consensus"]["skipped_single_cluster"], nlohmann::json::parse(R"(["grasp","move","drop"])"));
  const auto kept = run_graph("consensus_constant_kept", graph("{k_min: 2, k_max: 3, seed: 3, skip_single_cluster: false}"),
                              {{"labelings.csv", kMostlyConstant}});
  ASSERT_TRUE(kept.ok()) << failure_text(kept);
  EXPECT_EQ(results(kept)["consensus"]["labelings"], 5);
}

// When every labelling puts every item in one cluster, no candidate of two clusters or more
// agrees with any of them (ANMI 0 for all, the first an arbitrary cut): the consensus is the one
// cluster they agree on, whatever k_min says.
TEST(ConsensusNode, LabellingsThatAllKeepTheItemsTogetherGiveOneCluster) {
  const char* constant = "item,grasp,move\na,0,1\nb,0,1\nc,0,1\nd,0,1\n";
  const auto out = run_graph("consensus_all_constant", graph("{k_min: 2, k_max: 3, seed: 3}"),
                             {{"labelings.csv", constant}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["labels"]["labels"], nlohmann::json::parse("[0,0,0,0]"));
  EXPECT_EQ(r["consensus"]["k"], 1);
  EXPECT_EQ(r["consensus"]["clusters"], 1);
  EXPECT_DOUBLE_EQ(r["consensus"]["anmi"].get<double>(), 1.0);
  EXPECT_EQ(r["consensus"]["labelings"], 2);
}

TEST(ConsensusNode, AgreeingLabellingsGiveTheirPartitionWithAnmiOne) {
  const auto out = run_graph("consensus_agree", graph("{k_min: 2, k_max: 3, methods: [cspa, mcla], seed: 3}"),
                             {{"labelings.csv", kAgreeing}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["labels"], nlohmann::json::parse(R"({"items":["a","b","c","d","e","f"],"labels":[0,0,0,1,1,1]})"));
  EXPECT_EQ(r["consensus"]["method"], "cspa");
  EXPECT_EQ(r["method"], "cspa") << "the winner's name is emitted as well (Text), for eval.Summary";
  EXPECT_EQ(r["consensus"]["k"], 2);
  EXPECT_EQ(r["consensus"]["clusters"], 2);
  EXPECT_EQ(r["consensus"]["labelings"], 3);
  EXPECT_DOUBLE_EQ(r["consensus"]["anmi"].get<double>(), 1.0);
  ASSERT_EQ(r["consensus"]["candidates"].size(), 4u);  // (k=2, k=3) x (cspa, mcla)
  // anmi: methods x k; k = 2 recovers the partition exactly with both methods.
  EXPECT_EQ(r["anmi"]["rows"], nlohmann::json::parse(R"(["cspa","mcla"])"));
  EXPECT_EQ(r["anmi"]["columns"], nlohmann::json::parse(R"(["k=2","k=3"])"));
  EXPECT_DOUBLE_EQ(r["anmi"]["values"][0][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["anmi"]["values"][1][0].get<double>(), 1.0);
  // Candidates are tried k-major, methods in the given order; the table holds their ANMI.
  const auto& c = r["consensus"]["candidates"];
  const std::vector<std::pair<std::string, int>> order = {{"cspa", 2}, {"mcla", 2}, {"cspa", 3}, {"mcla", 3}};
  for (size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(c[i]["method"], order[i].first);
    EXPECT_EQ(c[i]["k"], order[i].second);
    EXPECT_EQ(r["anmi"]["values"][i % 2][i / 2], c[i]["anmi"]);
  }
}

TEST(ConsensusNode, NamesTheNonIntegerCell) {
  const auto out = run_graph("consensus_nonint", graph("{}"), {{"labelings.csv", "item,x,y\na,0,1\nb,1.5,0\n"}});
  EXPECT_NE(failure_text(out).find("labelings: non-integer value 1.5"), std::string::npos) << failure_text(out);
  EXPECT_NE(failure_text(out).find("row 1, column 0"), std::string::npos) << failure_text(out);
}

TEST(ConsensusNode, RefusesAnUnknownMethod) {
  const auto out = run_graph("consensus_method", graph("{methods: [cspa, kmeans]}"), {{"labelings.csv", kAgreeing}});
  EXPECT_NE(failure_text(out).find("node 'consensus' (cluster.Consensus) at t=0 ns: methods: unknown method 'kmeans'"),
            std::string::npos)
      << failure_text(out);
}

TEST(ConsensusNode, GroundTruthIsRefusedByValidation) {
  testing::expect_truth_refused("consensus_truth", "cluster.Consensus", "labelings");
}

}  // namespace
}  // namespace grounded
