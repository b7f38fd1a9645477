// The run's profile: CPU time per node in provenance.node_time when asked for (the task's thread
// and its parallel_for chunks elsewhere), the process CPU in provenance.cpu_s, and the table that
// `grounded run --profile` and `grounded profile RUN` print. The CPU checks are lower bounds on
// time that test.Burn spins until its own thread's clock has advanced, so load cannot fail them.
#include "engine/run_profile.h"

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "tests/engine/test_util.h"

namespace grounded::testing {
namespace {

using ::testing::HasSubstr;

RunOutcome run_burn(const std::string& name, int threads, int chunks, bool node_cpu = true) {
  const auto dir = temp_dir(name);
  RunRequest req;
  req.graph_path = write_graph(dir, R"(graph: burn
nodes:
  - {id: count, type: test.Counter, params: {count: 3}, outputs: {out: n}}
  - {id: burn, type: test.Burn, params: {ms: 20, chunks: )" + std::to_string(chunks) + R"(}, inputs: {in: n}}
)");
  req.output_dir = dir / "out";
  req.threads = threads;
  req.node_cpu = node_cpu;
  return run_graph_file(req);
}

TEST(RunProfile, NodeTimeHoldsEachNodesCpuSeconds) {
  const RunOutcome out = run_burn("profile-cpu", 1, 0);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  const auto& t = out.results_json["provenance"]["node_time"]["burn"];
  EXPECT_EQ(t["calls"].get<int>(), 4);  // three packets and the close
  EXPECT_GE(t["cpu_seconds"].get<double>(), 0.060);
  EXPECT_GE(t["seconds"].get<double>(), 0.060);
  EXPECT_GE(out.results_json["provenance"]["cpu_s"]["graph_process"].get<double>(), 0.060);
  EXPECT_TRUE(out.results_json["provenance"]["cpu_s"]["workers"].is_number());
}

// Reading a thread's CPU clock is a system call, two per node call: only a profiled run pays it.
// The process's CPU is recorded either way.
TEST(RunProfile, NodeCpuOnlyWhenAsked) {
  const RunOutcome out = run_burn("profile-off", 2, 4, false);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  const auto& p = out.results_json["provenance"];
  EXPECT_FALSE(p["node_time"]["burn"].contains("cpu_seconds")) << p["node_time"].dump();
  EXPECT_GE(p["node_time"]["burn"]["seconds"].get<double>(), 0.0);
  EXPECT_GE(p["cpu_s"]["graph_process"].get<double>(), 0.300);
  EXPECT_THAT(format_profile(out.results_json), HasSubstr("CPU per node is measured by grounded run --profile."));
}

TEST(RunProfile, ParallelChunksOnOtherThreadsCountToTheirNode) {
  // Per packet 20 ms on the task's thread and 4 x 20 ms in chunks, some of them on the pool's
  // other thread: 300 ms of CPU in all, whichever thread ran what. Without the chunks run
  // elsewhere it would be at most 240 ms where the other thread took one chunk a packet; the
  // bound leaves 50 ms for clock reads.
  const RunOutcome out = run_burn("profile-parallel", 2, 4);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  EXPECT_GE(out.results_json["provenance"]["node_time"]["burn"]["cpu_seconds"].get<double>(), 0.250)
      << out.results_json["provenance"]["node_time"].dump();
}

TEST(RunProfile, TableListsTheLongestNodesFirstWithTheirShareAndCpu) {
  const nlohmann::json results = {
      {"graph", "g"},
      {"provenance",
       {{"wall_s", 10.0},
        {"sim_s", 200.0},
        {"threads", 2},
        {"cpu_s", {{"graph_process", 6.0}, {"workers", 12.0}}},
        {"node_time",
         {{"session", {{"calls", 5}, {"seconds", 8.0}, {"cpu_seconds", 0.8}}},
          {"track", {{"calls", 500}, {"seconds", 2.0}, {"cpu_seconds", 1.9}}},
          {"tiny", {{"calls", 1}, {"seconds", 0.01}, {"cpu_seconds", 0.01}}}}}}}};
  const std::string text = format_profile(results);
  EXPECT_THAT(text, HasSubstr("profile of g: 10.0 s wall, 200.0 s simulated (20.0x real time), 2 thread(s)"));
  EXPECT_THAT(text, HasSubstr("CPU: 6.0 s in the graph's process, 12.0 s in trial workers (1.80 cores busy on average)"));
  EXPECT_THAT(text, HasSubstr("session          5        8.0   80.0%        0.8      10%"));
  EXPECT_THAT(text, HasSubstr("track          500        2.0   20.0%        1.9      95%"));
  EXPECT_LT(text.find("session "), text.find("track "));
  EXPECT_THAT(text, HasSubstr("(1 more node(s) under 0.05 s: 0.01 s together)"));
  EXPECT_EQ(text.find("tiny"), std::string::npos);
  EXPECT_EQ(text.find("measured by"), std::string::npos);
  EXPECT_THAT(format_profile(results, 0.0), HasSubstr("tiny             1        0.0    0.1%        0.0     100%"));
}

TEST(RunProfile, TableOfAnEarlierRunWithoutCpuTimes) {
  const nlohmann::json results = {{"graph", "old"},
                                  {"provenance", {{"wall_s", 4.0}, {"node_time", {{"a", {{"calls", 2}, {"seconds", 1.0}}}}}}}};
  const std::string text = format_profile(results);
  EXPECT_THAT(text, HasSubstr("a             2        1.0   25.0%          -        -"));
  EXPECT_EQ(text.find("CPU:"), std::string::npos);
  EXPECT_THAT(text, HasSubstr("CPU per node is measured by grounded run --profile."));
}

TEST(RunProfile, NotAResultsFileIsAnError) {
  EXPECT_THROW(format_profile(nlohmann::json::object()), std::invalid_argument);
  EXPECT_THROW(format_profile({{"provenance", {{"wall_s", 1.0}}}}), std::invalid_argument);
  EXPECT_THROW(format_profile(nlohmann::json::array()), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::testing
