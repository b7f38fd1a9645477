#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "engine/scheduler.h"
#include "engine/thread_pool.h"
#include "tests/engine/test_util.h"

namespace grounded {
namespace {

using testing::temp_dir;
using testing::write_graph;

RunOutcome run(const std::string& name, const std::string& yaml, int threads = 1) {
  const auto dir = temp_dir(name);
  RunRequest req;
  req.graph_path = write_graph(dir, yaml);
  req.output_dir = dir / "out";
  req.threads = threads;
  return run_graph_file(req);
}

TEST(Scheduler, JoinsStreamsByTimestamp) {
  // b arrives only every other timestamp: a+b where both exist, a alone otherwise.
  const auto out = run("join", R"(
graph: join
nodes:
  - {id: a, type: test.Counter, params: {count: 6, period_ns: 10}, outputs: {out: a}}
  - {id: b, type: test.Counter, params: {count: 3, period_ns: 20}, outputs: {out: b}}
  - {id: add, type: test.Add, inputs: {a: a, b: b}, outputs: {sum: s}}
  - {id: sink, type: test.Sink, inputs: {in: s}}
)");
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  // t=0: 0+0, 10: 1, 20: 2+1, 30: 3, 40: 4+2, 50: 5
  const nlohmann::json expected = nlohmann::json::parse("[[0,0],[10,1],[20,3],[30,3],[40,6],[50,5]]");
  EXPECT_EQ(out.results_json["results"]["sink"], expected);
}

TEST(Scheduler, ClosingNodeEmitsAfterItsInputsEnd) {
  const auto out = run("close", R"(
graph: close
nodes:
  - {id: a, type: test.Counter, params: {count: 4}, outputs: {out: a}}
  - {id: sink, type: test.Sink, inputs: {in: a}, outputs: {total: total}}
  - {id: total, type: test.Sink, inputs: {in: total}}
)");
  ASSERT_TRUE(out.ok());
  ASSERT_EQ(out.results_json["results"]["total"].size(), 1u);
  EXPECT_EQ(out.results_json["results"]["total"][0][1], 6);
  // Stamped after the last input (3000 ns), so downstream order stays causal.
  EXPECT_GE(out.results_json["results"]["total"][0][0].get<int64_t>(), 3001);
}

TEST(Scheduler, EmptySourceStillClosesEverything) {
  const auto out = run("empty", R"(
graph: empty
nodes:
  - {id: a, type: test.Counter, params: {count: 0}, outputs: {out: a}}
  - {id: sink, type: test.Sink, inputs: {in: a}}
)");
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out.results_json["results"]["sink"], nlohmann::json::array());
}

TEST(Scheduler, NodeFailureNamesNodeAndTimestampAndKeepsResults) {
  const auto out = run("fail", R"(
graph: fail
nodes:
  - {id: a, type: test.Counter, params: {count: 10, period_ns: 5}, outputs: {out: a}}
  - {id: boom, type: test.Fail, params: {at: 4}, inputs: {in: a}, outputs: {out: b}}
  - {id: sink, type: test.Sink, inputs: {in: b}}
)");
  ASSERT_TRUE(out.diagnostics.ok());
  ASSERT_FALSE(out.status);
  EXPECT_NE(out.status.error().message().find("node 'boom' (test.Fail) at t=20 ns: asked to fail"), std::string::npos)
      << out.status.error().message();
  // What was produced before the failure is in results.json.
  const auto saved = nlohmann::json::parse(testing::slurp(out.output_dir / "results.json"));
  EXPECT_EQ(saved["results"]["sink"].size(), 4u);
  EXPECT_TRUE(saved.contains("error"));
}

TEST(Scheduler, TimestampsGoingBackwardsAreAnError) {
  const auto out = run("backwards", R"(
graph: backwards
nodes:
  - {id: bad, type: test.Backwards, outputs: {out: x}}
  - {id: sink, type: test.Sink, inputs: {in: x}}
)");
  ASSERT_FALSE(out.status);
  EXPECT_NE(out.status.error().message().find("timestamps on a stream must increase"), std::string::npos);
}

TEST(Scheduler, SourceThatNeverProducesIsReportedNotHung) {
  const auto out = run("idle", R"(
graph: idle
nodes:
  - {id: quiet, type: test.Idle, outputs: {out: x}}
  - {id: sink, type: test.Sink, inputs: {in: x}}
)");
  ASSERT_FALSE(out.status);
  EXPECT_NE(out.status.error().message().find("source node 'quiet' (test.Idle) made no progress"), std::string::npos)
      << out.status.error().message();
}

TEST(Scheduler, BackPressureKeepsQueuesBounded) {
  // A source that emits 50 packets per call into a chain: the scheduler must
  // not let it run ahead unboundedly; the observable contract is that the
  // result is the same as with one packet per call.
  auto yaml = [](int per_call) {
    return "graph: bp\nnodes:\n  - {id: a, type: test.Counter, params: {count: 500, per_call: " + std::to_string(per_call) +
           "}, outputs: {out: a}}\n  - {id: s, type: test.Scale, params: {factor: 3}, inputs: {in: a}, outputs: {out: b}}\n"
           "  - {id: sink, type: test.Sink, inputs: {in: b}}\n";
  };
  const auto one = run("bp1", yaml(1));
  const auto many = run("bp50", yaml(50));
  ASSERT_TRUE(one.ok() && many.ok());
  EXPECT_EQ(one.results_json["results"], many.results_json["results"]);
  EXPECT_EQ(one.results_json["results"]["sink"][499][1], 1497);
}

TEST(Scheduler, NodeSeedsDependOnGraphSeedAndId) {
  EXPECT_EQ(node_seed(1, "a"), node_seed(1, "a"));
  EXPECT_NE(node_seed(1, "a"), node_seed(2, "a"));
  EXPECT_NE(node_seed(1, "a"), node_seed(1, "b"));
}

TEST(Scheduler, ForeachExpandsCartesianProduct) {
  const auto out = run("foreach", R"(
graph: fe
params: {factors: [2, 3]}
nodes:
  - {id: src, type: test.Counter, params: {count: 3}, outputs: {out: x}}
  - foreach: {f: "${factors}", m: [multiply, negate]}
    nodes:
      - {id: "scale_${f}_${m}", type: test.Scale, params: {factor: "${f}", mode: "${m}"}, inputs: {in: x}, outputs: {out: "y_${f}_${m}"}}
      - {id: "sink_${f}_${m}", type: test.Sink, inputs: {in: "y_${f}_${m}"}}
)");
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string();
  const auto& r = out.results_json["results"];
  EXPECT_EQ(r["sink_2_multiply"][2][1], 4);
  EXPECT_EQ(r["sink_3_multiply"][2][1], 6);
  EXPECT_EQ(r["sink_3_negate"][2][1], -2);
  EXPECT_EQ(r.size(), 4u);
}

TEST(Scheduler, IncludeWithVariables) {
  const auto dir = temp_dir("include");
  testing::write_graph(dir, R"(
graph: part
params: {factor: 1}
nodes:
  - {id: "scale_${name}", type: test.Scale, params: {factor: "${factor}"}, inputs: {in: x}, outputs: {out: "y_${name}"}}
  - {id: "sink_${name}", type: test.Sink, inputs: {in: "y_${name}"}}
)", "part.yaml");
  RunRequest req;
  req.graph_path = write_graph(dir, R"(
graph: main
nodes:
  - {id: src, type: test.Counter, params: {count: 2}, outputs: {out: x}}
  - {include: part.yaml, with: {name: ten, factor: 10}}
  - {include: part.yaml, with: {name: one}}
)");
  req.output_dir = dir / "out";
  const auto out = run_graph_file(req);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string();
  EXPECT_EQ(out.results_json["results"]["sink_ten"][1][1], 10);
  EXPECT_EQ(out.results_json["results"]["sink_one"][1][1], 1);
}

TEST(Scheduler, SetOverridesParamWithItsType) {
  const auto dir = temp_dir("set");
  RunRequest req;
  req.graph_path = write_graph(dir, R"(
graph: set
params: {n: 2}
nodes:
  - {id: src, type: test.Counter, params: {count: "${n}"}, outputs: {out: x}}
  - {id: sink, type: test.Sink, inputs: {in: x}}
)");
  req.output_dir = dir / "out";
  req.load.overrides = {{"n", "7"}};
  const auto out = run_graph_file(req);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string();
  EXPECT_EQ(out.results_json["results"]["sink"].size(), 7u);
  EXPECT_EQ(out.results_json["provenance"]["params"]["n"], 7);
}

}  // namespace
}  // namespace grounded

namespace grounded {
namespace {

TEST(ThreadPool, RunsEveryIndexOnceAndNestsWithoutDeadlock) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    std::vector<std::atomic<int>> hits(64);
    pool.run(8, [&](size_t outer) {
      pool.run(8, [&](size_t inner) { hits[outer * 8 + inner]++; });
    });
    for (auto& h : hits) EXPECT_EQ(h.load(), 1);
  }
}

TEST(ThreadPool, AnExceptionInAJobReachesTheCaller) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.run(16, [](size_t i) {
                 if (i == 5) throw std::invalid_argument("job 5");
               }),
               std::invalid_argument);
}

}  // namespace
}  // namespace grounded
