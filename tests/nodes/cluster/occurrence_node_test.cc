// cluster.Occurrence and cluster.ZScore through a graph: outcome labels of
// interactions named <object>/<trial> (a user's item,label CSV) to per-object
// class distributions, then z-scored per class.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded {
namespace {

using testing::failure_text;
using testing::results;
using testing::run_graph;

// cup: classes 0, 0, 1; box: 1, 1 and one interaction without a class.
const char* kOutcomes = "item,label\ncup/0,0\ncup/1,0\ncup/2,1\nbox/0,1\nbox/1,1\nbox/2,-1\n";

std::string graph(const std::string& params) {
  return R"(
graph: occurrence
nodes:
  - {id: read, type: io.ReadCsv, params: {path: outcomes.csv}, outputs: {table: outcomes}}
  - {id: occurrence, type: cluster.Occurrence, params: )" +
         params + R"(, inputs: {outcomes: outcomes}, outputs: {occurrence: h}}
  - {id: zscore, type: cluster.ZScore, inputs: {in: h}, outputs: {out: z}}
  - {id: h, type: io.WriteJson, inputs: {in: h}}
  - {id: z, type: io.WriteJson, inputs: {in: z}}
)";
}

TEST(OccurrenceNode, ProbabilitiesPerObjectThenZScores) {
  const auto out = run_graph("occurrence_prob", graph("{}"), {{"outcomes.csv", kOutcomes}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["h"]["rows"], nlohmann::json::parse(R"(["cup","box"])"));
  EXPECT_EQ(r["h"]["columns"], nlohmann::json::parse(R"(["class0","class1"])"));
  const auto& h = r["h"]["values"];
  EXPECT_DOUBLE_EQ(h[0][0].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(h[0][1].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(h[1][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(h[1][1].get<double>(), 1.0);  // the unclassified trial is not counted
  EXPECT_EQ(r["occurrence"], nlohmann::json::parse(R"({"classes":2,"interactions":6,"objects":2})"));
  // Two rows: each column's z-scores are +-(1/2) / sqrt(1/2) = +-sqrt(1/2) (ddof 1).
  const auto& z = r["z"]["values"];
  EXPECT_NEAR(z[0][0].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(z[1][0].get<double>(), -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(z[0][1].get<double>(), -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(z[1][1].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(r["z"]["rows"], r["h"]["rows"]);
}

TEST(OccurrenceNode, CountsWithAFixedNumberOfClasses) {
  const auto out = run_graph("occurrence_counts", graph("{norm: counts, classes: 3}"), {{"outcomes.csv", kOutcomes}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  EXPECT_EQ(results(out)["h"]["values"], nlohmann::json::parse("[[2.0,1.0,0.0],[0.0,2.0,0.0]]"));
  EXPECT_EQ(results(out)["h"]["columns"].size(), 3u);
}

TEST(OccurrenceNode, NamesTheItemAboveTheClassCount) {
  const auto out = run_graph("occurrence_classes", graph("{classes: 1}"), {{"outcomes.csv", kOutcomes}});
  EXPECT_NE(failure_text(out).find("outcomes: item 'cup/2' has class 1, but classes is 1"), std::string::npos)
      << failure_text(out);
}

TEST(OccurrenceNode, RefusesAMatrixOfSeveralColumns) {
  const auto out = run_graph("occurrence_cols", graph("{}"), {{"outcomes.csv", "item,x,y\ncup/0,0,1\n"}});
  EXPECT_NE(failure_text(out).find(": outcomes: a label Matrix needs one column (item,label), got 2"), std::string::npos)
      << failure_text(out);
  EXPECT_EQ(failure_text(out).find("outcomes: outcomes:"), std::string::npos) << "the port named twice";
}

TEST(OccurrenceNode, GroundTruthIsRefusedByValidation) {
  testing::expect_truth_refused("occurrence_truth", "cluster.Occurrence", "outcomes");
}

}  // namespace
}  // namespace grounded
