// cluster.JoinColumns through a graph: rows matched by name whatever their order, missing items
// filled and counted, columns named by stream.
#include <gtest/gtest.h>

#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded {
namespace {

using testing::failure_text;
using testing::results;
using testing::run_graph;

TEST(JoinColumnsNode, MatchesRowsByNameAndFillsMissingItems) {
  const auto out = run_graph("join_columns", R"(
graph: join
nodes:
  - {id: a, type: io.ReadCsv, params: {path: a.csv}, outputs: {table: occ_a}}
  - {id: b, type: io.ReadCsv, params: {path: b.csv}, outputs: {table: occ_b}}
  - {id: join, type: cluster.JoinColumns, params: {fill: -1}, inputs: {in: ["occ_*"]}, outputs: {out: joined}}
  - {id: show, type: io.WriteJson, inputs: {in: joined}}
)",
                             {{"a.csv", "item,c0,c1\nx,1,2\ny,3,4\nz,5,6\n"}, {"b.csv", "item,k\nz,9\nx,7\n"}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out);
  EXPECT_EQ(r["join"]["filled_cells"], 1);
  EXPECT_EQ(r["show"]["rows"], nlohmann::json::parse(R"(["x","y","z"])"));
  EXPECT_EQ(r["show"]["columns"], nlohmann::json::parse(R"(["occ_a:c0","occ_a:c1","occ_b:k"])"));
  EXPECT_EQ(r["show"]["values"], nlohmann::json::parse("[[1,2,7],[3,4,-1],[5,6,9]]"));
}

}  // namespace
}  // namespace grounded
