// Determinism contract (DESIGN.md "Scheduler", "Record / replay"): the same
// graph, seed and inputs give byte-identical results.json outside
// provenance, with 1 or 2 threads, and when the sources are replaced by a
// log recorded from the first run. Artefacts stay in the build tree.
#include <gtest/gtest.h>

#include "engine/record_log.h"
#include "tests/engine/test_util.h"

namespace grounded {
namespace {

using testing::temp_dir;
using testing::write_graph;

const char* kGraph = R"(
graph: determinism
params: {seed: 7, n: 300}
nodes:
  - {id: a, type: test.Counter, params: {count: "${n}", period_ns: 10, per_call: 3}, outputs: {out: a}}
  - {id: b, type: test.Counter, params: {count: "${n}", period_ns: 15}, outputs: {out: b}}
  - {id: noise_a, type: test.Noise, params: {work: 256}, inputs: {in: a}, outputs: {out: na}}
  - {id: noise_b, type: test.Noise, params: {work: 256}, inputs: {in: b}, outputs: {out: nb}}
  - {id: add, type: test.Add, inputs: {a: na, b: nb}, outputs: {sum: s}}
  - {id: sink, type: test.Sink, inputs: {in: s}, outputs: {total: t}}
  - {id: total, type: test.Sink, inputs: {in: t}}
)";

std::string deterministic_part(const RunOutcome& out) { return strip_provenance(out.results_json).dump(2); }

RunOutcome run(const std::filesystem::path& dir, int threads, std::optional<std::string> record = {},
               std::optional<std::string> replay = {}, std::optional<uint64_t> seed = {}) {
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / ("out-" + std::to_string(threads) + (record ? "-rec" : "") + (replay ? "-replay" : "") +
                          (seed ? "-s" + std::to_string(*seed) : ""));
  req.threads = threads;
  req.record_path = record;
  req.replay_path = replay;
  req.load.seed = seed;
  auto out = run_graph_file(req);
  EXPECT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  return out;
}

TEST(Determinism, SameBytesOnAnyThreadCountAndAfterReplay) {
  const auto dir = temp_dir("determinism");
  write_graph(dir, kGraph);
  const auto log = (dir / "run.glog").string();
  const auto one = run(dir, 1, log);
  const auto two = run(dir, 2);
  const auto replayed = run(dir, 2, {}, log);
  ASSERT_FALSE(one.results_json["results"]["sink"].empty());
  EXPECT_EQ(deterministic_part(one), deterministic_part(two));
  EXPECT_EQ(deterministic_part(one), deterministic_part(replayed));
  // The results file on disk is the same bytes too, outside provenance.
  const auto on_disk = nlohmann::json::parse(testing::slurp(one.output_dir / "results.json"));
  EXPECT_EQ(strip_provenance(on_disk).dump(2), deterministic_part(one));
}

TEST(Determinism, SeedChangesTheResult) {
  const auto dir = temp_dir("determinism-seed");
  write_graph(dir, kGraph);
  EXPECT_NE(deterministic_part(run(dir, 1, {}, {}, 7)), deterministic_part(run(dir, 1, {}, {}, 8)));
}

// The graph's param `seed` (this graph has one): a replay takes the recorded seed unless the
// command line gives one, as --seed S or as --set seed=S, and either gives what a run at S gives.
TEST(Replay, TheSeedOnTheCommandLineWinsOverTheRecordedOne) {
  const auto dir = temp_dir("replay-seed");
  write_graph(dir, kGraph);
  const auto log = (dir / "run.glog").string();
  const auto recorded = run(dir, 1, log);
  const auto at_8 = run(dir, 1, {}, {}, 8);
  EXPECT_EQ(deterministic_part(run(dir, 2, {}, log)), deterministic_part(recorded));
  EXPECT_EQ(deterministic_part(run(dir, 2, {}, log, 8)), deterministic_part(at_8));
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / "out-replay-set-seed";
  req.replay_path = log;
  req.load.overrides = {{"seed", "8"}};
  const RunOutcome by_set = run_graph_file(req);
  ASSERT_TRUE(by_set.ok()) << by_set.diagnostics.to_string();
  EXPECT_EQ(deterministic_part(by_set), deterministic_part(at_8));
  EXPECT_EQ(by_set.results_json["provenance"]["seed"], 8);
}

TEST(Replay, ReplayOfACutLogUsesEveryWholeRecord) {
  const auto dir = temp_dir("replay-cut");
  write_graph(dir, kGraph);
  const auto log = (dir / "run.glog").string();
  (void)run(dir, 1, log);
  const auto size = std::filesystem::file_size(log);
  std::filesystem::resize_file(log, size - 37);  // cut inside the last frames
  auto reader = LogReader::open(log);
  ASSERT_TRUE(reader);
  uint64_t records = 0;
  while (true) {
    auto r = reader->next();
    ASSERT_TRUE(r) << r.error().to_string();
    if (!r->has_value()) break;
    ++records;
  }
  EXPECT_GT(records, 100u);
  EXPECT_TRUE(reader->truncated() || !reader->complete());
}

TEST(Replay, MissingStreamIsAClearError) {
  const auto dir = temp_dir("replay-missing");
  write_graph(dir, kGraph);
  const auto log = (dir / "run.glog").string();
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / "rec";
  req.record_path = log;
  req.record_streams = {"na"};
  ASSERT_TRUE(run_graph_file(req).ok());
  req.output_dir = dir / "replay";
  req.record_path.reset();
  req.record_streams.clear();
  req.replay_path = log;
  const auto out = run_graph_file(req);
  ASSERT_FALSE(out.status);
  EXPECT_NE(out.status.error().message().find("cannot replay source node 'a': stream 'a' is not in"), std::string::npos)
      << out.status.error().message();
}

}  // namespace
}  // namespace grounded
