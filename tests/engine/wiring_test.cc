// Input wiring beyond one stream per port: `where:` metadata filters, `many` inputs wired to a
// list or a `*` pattern, and the run-level figures nodes may report (sim_s, the summary node).
#include <gtest/gtest.h>

#include <atomic>

#include "tests/engine/test_util.h"

namespace grounded {
namespace {

using testing::temp_dir;
using testing::write_graph;

RunOutcome run(const std::string& name, const std::string& yaml) {
  const auto dir = temp_dir(name);
  RunRequest req;
  req.graph_path = write_graph(dir, yaml);
  req.output_dir = dir / "out";
  return run_graph_file(req);
}

std::string errors(const RunOutcome& out) { return out.diagnostics.to_string() + (out.status ? "" : out.status.error().to_string()); }

TEST(Wiring, WhereFilterPassesOnlyMatchingMetadata) {
  // test.Counter tags value i with trial i.
  const auto out = run("where", R"(
graph: where
nodes:
  - {id: a, type: test.Counter, params: {count: 6, period_ns: 10}, outputs: {out: a}}
  - {id: odd, type: test.Sink, inputs: {in: {stream: a, where: {trial: [1, 3, 5]}}}}
  - {id: two, type: test.Sink, inputs: {in: {stream: a, where: {trial: 2}}}}
  - {id: all, type: test.Sink, inputs: {in: a}}
)");
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& r = out.results_json["results"];
  EXPECT_EQ(r["odd"], nlohmann::json::parse("[[10,1],[30,3],[50,5]]"));
  EXPECT_EQ(r["two"], nlohmann::json::parse("[[20,2]]"));
  EXPECT_EQ(r["all"].size(), 6u);
}

TEST(Wiring, ManyInputTakesAListAndPatternsInNameOrder) {
  const auto out = run("many", R"(
graph: many
nodes:
  - {id: a, type: test.Counter, params: {count: 3}, outputs: {out: c_b}}
  - {id: b, type: test.Counter, params: {count: 5}, outputs: {out: c_a}}
  - {id: c, type: test.Counter, params: {count: 2}, outputs: {out: d}}
  - {id: list, type: test.SumMany, inputs: {in: [d, c_b]}}
  - {id: pattern, type: test.SumMany, inputs: {in: ["c_*"]}, params: {simulated_s: 0.5}}
)");
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& r = out.results_json["results"];
  EXPECT_EQ(r["list"], nlohmann::json::parse(R"({"d": 1, "c_b": 3})"));
  EXPECT_EQ(r["pattern"], nlohmann::json::parse(R"({"c_a": 10, "c_b": 3})"));
  // 8 packets reached `pattern`, each reported as half a simulated second.
  EXPECT_DOUBLE_EQ(out.results_json["provenance"]["sim_s"].get<double>(), 4.0);
}

TEST(Wiring, NodeNamedSummaryIsLiftedToTheTop) {
  const auto out = run("summary", R"(
graph: summary
nodes:
  - {id: a, type: test.Counter, params: {count: 3}, outputs: {out: a}}
  - {id: summary, type: test.SumMany, inputs: {in: [a]}}
)");
  ASSERT_TRUE(out.ok()) << errors(out);
  EXPECT_EQ(out.results_json["summary"], nlohmann::json::parse(R"({"a": 3})"));
  EXPECT_FALSE(out.results_json["results"].contains("summary"));
}

TEST(Wiring, InterruptStopsSourcesAndStillClosesEveryNode) {
  const auto dir = temp_dir("interrupt");
  std::atomic<bool> interrupt{true};
  RunRequest req;
  req.graph_path = write_graph(dir, R"(
graph: interrupt
nodes:
  - {id: a, type: test.Counter, params: {count: 1000000}, outputs: {out: a}}
  - {id: sink, type: test.Sink, inputs: {in: a}, outputs: {total: total}}
  - {id: total, type: test.Sink, inputs: {in: total}}
)");
  req.output_dir = dir / "out";
  req.interrupt = &interrupt;
  const RunOutcome out = run_graph_file(req);
  ASSERT_TRUE(out.ok()) << errors(out);
  EXPECT_TRUE(out.results_json["interrupted"].get<bool>());
  EXPECT_TRUE(out.results_json["results"].value("sink", nlohmann::json()).empty()) << "the source was stopped before its first packet";
  EXPECT_EQ(out.results_json["results"]["total"].size(), 1u) << "close() still ran downstream";
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "results.json"));
}

TEST(Wiring, BadWiringIsReportedWithItsPlace) {
  const auto nothing = run("nomatch", R"(
graph: nomatch
nodes:
  - {id: a, type: test.Counter, outputs: {out: a}}
  - {id: s, type: test.SumMany, inputs: {in: ["z_*"]}}
)");
  EXPECT_NE(errors(nothing).find("graph.yaml:5:"), std::string::npos) << errors(nothing);
  EXPECT_NE(errors(nothing).find("the pattern 'z_*' matches no stream"), std::string::npos) << errors(nothing);
  const auto single = run("single", R"(
graph: single
nodes:
  - {id: a, type: test.Counter, outputs: {out: a}}
  - {id: b, type: test.Counter, outputs: {out: b}}
  - {id: s, type: test.Sink, inputs: {in: [a, b]}}
)");
  EXPECT_NE(errors(single).find("input 'in' of test.Sink takes one stream, not a list"), std::string::npos)
      << errors(single);
  const auto field = run("field", R"(
graph: field
nodes:
  - {id: a, type: test.Counter, outputs: {out: a}}
  - {id: s, type: test.Sink, inputs: {in: {stream: a, where: {behavior: shake}}}}
)");
  EXPECT_NE(errors(field).find("unknown metadata field (in inputs.in.where) key 'behavior' (did you mean 'behaviour'?)"),
            std::string::npos)
      << errors(field);
}

}  // namespace
}  // namespace grounded
