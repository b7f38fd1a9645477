// The thesis's chapter graphs end to end on the simulation, at small trial counts and object
// subsets so that CI can afford them (issue 7, "Tests"). The expectations are coarse, but each
// fails when a stage of the pipeline is broken: sessions that record nothing, trackers that see
// nothing, categorisations that never reach the summary, a visual model that predicts nothing.
// Also: determinism across thread counts, record/replay of a session, and a recording session
// killed with SIGKILL.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "engine/graph_runner.h"
#include "engine/record_log_scan.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

std::string graph(const std::string& name) { return (fs::path(GROUNDED_SOURCE_DIR) / "graphs" / name).string(); }

RunOutcome run(const std::string& name, const std::string& out, std::vector<std::pair<std::string, std::string>> sets,
               int threads = 1, std::optional<std::string> record = {}, std::optional<std::string> replay = {}) {
  RunRequest req;
  req.graph_path = graph(name);
  req.output_dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / out;
  req.load.overrides = std::move(sets);
  req.threads = threads;
  req.record_path = record;
  req.replay_path = replay;
  return run_graph_file(req);
}

std::string errors(const RunOutcome& o) {
  return o.diagnostics.to_string() + (o.status ? "" : o.status.error().to_string());
}

size_t csv_rows(const fs::path& p) {
  std::ifstream in(p);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n == 0 ? 0 : n - 1;  // header
}

const std::vector<std::pair<std::string, std::string>> kCh4Small = {
    {"trials", "3"}, {"objects", "[big_green_bucket, big_green_bucket/flipped, small_purple_bucket, small_purple_bucket/flipped]"}};

TEST(Chapter4, PushOutcomesCategoriesAndNovelObjects) {
  const RunOutcome out = run("ch4_push.yaml", "ch4", kCh4Small);
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& s = out.results_json["summary"];
  const double trials = s["session_trials"].get<double>();
  EXPECT_EQ(trials + s["session_skipped_trials"].get<double>(), 12);
  EXPECT_GE(trials, 10) << "most pushes must happen";
  // One co-movement row per push that ran, tracked from the RGB-D frames.
  EXPECT_EQ(double(csv_rows(out.output_dir / "co_movement.csv")), trials);
  int pushes = 0;
  for (const auto& [cls, n] : s["interactions"]["push"].items()) pushes += n.get<int>();
  EXPECT_EQ(pushes, int(trials)) << "every push has its ground truth for evaluation";
  EXPECT_GE(s["outcome_classes"].get<int>(), 2) << "the pushes all look alike: tracking or features are broken";
  EXPECT_GE(s["categories"].get<int>(), 1);
  EXPECT_EQ(s["novel_total"].get<int>(), 20) << "every novel object is looked at and categorised";
  EXPECT_TRUE(s.contains("information_gain"));
  EXPECT_GT(out.results_json["provenance"]["sim_s"].get<double>(), 12 * 10.0) << "simulated time is counted";
}

TEST(Chapter5, TwelveCombinationsConsensusAndNovelObjects) {
  const RunOutcome out = run("ch5_multimodal.yaml", "ch5",
                             {{"trials", "2"}, {"objects", "[red_bucket, red_bucket/flipped, styrofoam_bucket, styrofoam_bucket/flipped]"}});
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& s = out.results_json["summary"];
  ASSERT_EQ(s["combinations"].size(), 12u) << s.dump(1);
  for (const char* b : {"drop_block", "grasp_object", "move_right", "shake", "flip", "drop_object"})
    for (const char* m : {"audio", "vision"}) {
      const std::string key = std::string(b) + "/" + m;
      ASSERT_TRUE(s["combinations"].contains(key)) << key;
      const auto& c = s["combinations"][key];
      EXPECT_GE(c["information_gain"].get<double>(), 0.0) << key;
      EXPECT_LE(c["information_gain"].get<double>(), 1.0 + 1e-9) << key;
      EXPECT_GE(c["clusters"].get<int>(), 1) << key;
      EXPECT_TRUE(c.contains("baseline_mean") && c.contains("misclassified")) << key;
    }
  EXPECT_GE(s["unified"]["k"].get<int>(), 1);
  EXPECT_TRUE(s["unified"].contains("information_gain"));
  const std::string method = s["unified"].value("method", "");
  EXPECT_TRUE(method == "cspa" || method == "hgpa" || method == "mcla")
      << "the consensus function that won: " << method;
  EXPECT_EQ(s["novel_total"].get<int>(), 30);
  // Robustness (c): the 12 occurrence vectors concatenated and clustered directly.
  EXPECT_GE(s["concatenated"]["clusters"].get<int>(), 1);
  EXPECT_TRUE(s["concatenated"].contains("information_gain"));
  // The drop lands inside an upright container in most trials (ground truth, counted only in
  // the session's record): the physics made it happen.
  EXPECT_GE(s["interactions"]["drop_block"].value("block_inside", 0), 2);
}

// A quick run on an object and its flipped twin (README: `--set 'objects=[a, b]'`): two training
// views for the visual model's three neighbours, so both vote (`fewer_rows: all`), and the run
// reaches its summary instead of stopping at the k-NN.
TEST(Chapter5, RunsOnTwoObjects) {
  const RunOutcome out = run("ch5_multimodal.yaml", "ch5_two", {{"trials", "1"}, {"objects", "[red_bucket, red_bucket/flipped]"}});
  ASSERT_TRUE(out.ok()) << errors(out);
  EXPECT_EQ(out.results_json["results"]["visual_model"]["k"], 2);
  const auto& s = out.results_json["summary"];
  EXPECT_EQ(s["novel_total"].get<int>(), 30);
  EXPECT_EQ(s["combinations"].size(), 12u);
  // The robustness study on these data: check (b) would remove both objects, and says so.
  const RunOutcome robustness =
      run("ch5_robustness.yaml", "ch5_two_robustness", {{"data", out.output_dir.string()}, {"skewed_keep", "1"}});
  ASSERT_FALSE(robustness.ok());
  EXPECT_NE(errors(robustness).find("check b removes one object of each class from every combination, and the data "
                                    "has 2 objects in as many classes"),
            std::string::npos)
      << errors(robustness);
}

TEST(Chapter6, DependencyGraphStringsAndCategories) {
  const RunOutcome out = run("ch6_dependency.yaml", "ch6",
                             {{"objects", "[red_bucket, red_bucket/flipped]"}, {"blocks", "[tennis_ball, purple_block]"}});
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& s = out.results_json["summary"];
  EXPECT_GE(out.results_json["summary"]["session_trials"].get<double>(), 3) << "2 blocks x 2 objects";
  EXPECT_GE(s["outcome_classes"].get<int>(), 1);
  EXPECT_GE(s["categories"].get<int>(), 1);
  EXPECT_TRUE(s.contains("information_gain"));
  EXPECT_EQ(csv_rows(out.output_dir / "occurrence.csv"), 2u);
  // Hand, block and object all depend on each other (3 edges) only while the block is inside: the
  // tennis ball and the purple block fall into the upright bucket and are waved with it, and roll or
  // slide off the flipped one (42 and 36 such windows of 351, and none, at HEAD). A tracker, flow
  // cap, movement detector or G-test that broke would lose the first or blur the second.
  std::map<std::string, int> three_edge_windows;
  std::ifstream edges(out.output_dir / "dependency_edges.csv");
  std::string line;
  std::getline(edges, line);
  ASSERT_EQ(line, "item,object,trial,block,behaviour,row,edges");
  while (std::getline(edges, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 7u) << line;
    three_edge_windows[cells[1] + " " + cells[3]] += cells[6] == "3";
  }
  for (const std::string block : {"tennis_ball", "purple_block"}) {
    EXPECT_GE(three_edge_windows["red_bucket " + block], 20) << block;
    EXPECT_LE(three_edge_windows["red_bucket/flipped " + block], 5) << block;
  }
}

TEST(Chapters, SameSeedSameResultsOnAnyThreadCount) {
  const std::vector<std::pair<std::string, std::string>> tiny = {{"trials", "2"},
                                                                 {"objects", "[small_red_bucket, small_red_bucket/flipped]"}};
  const RunOutcome one = run("ch4_push.yaml", "ch4-t1", tiny, 1);
  const RunOutcome two = run("ch4_push.yaml", "ch4-t2", tiny, 2);
  ASSERT_TRUE(one.ok()) << errors(one);
  ASSERT_TRUE(two.ok()) << errors(two);
  EXPECT_EQ(strip_provenance(one.results_json), strip_provenance(two.results_json));
}

// A session recorded with --record and run again from the log (`--hal replay:LOG`) gives the
// same results.json outside provenance, without simulating anything.
TEST(Chapters, RecordedSessionReplaysToTheSameResults) {
  const std::vector<std::pair<std::string, std::string>> tiny = {{"trials", "1"},
                                                                 {"objects", "[small_red_bucket, small_red_bucket/flipped]"}};
  const std::string log = (fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / "ch4-session.log").string();
  const RunOutcome recorded = run("ch4_push.yaml", "ch4-rec", tiny, 1, log);
  ASSERT_TRUE(recorded.ok()) << errors(recorded);
  const RunOutcome replayed = run("ch4_push.yaml", "ch4-replay", tiny, 1, {}, log);
  ASSERT_TRUE(replayed.ok()) << errors(replayed);
  EXPECT_EQ(strip_provenance(recorded.results_json), strip_provenance(replayed.results_json));
  EXPECT_GT(recorded.results_json["provenance"]["sim_s"].get<double>(), 0.0);
  EXPECT_EQ(replayed.results_json["provenance"]["sim_s"].get<double>(), 0.0) << "a replay simulates nothing";
  fs::remove(log);
}

// `grounded run ... --record LOG` killed with SIGKILL mid-session: every whole record reads back.
TEST(Chapters, KilledRecordingSessionLeavesAReadableLog) {
  const fs::path dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / "ch4-killed";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "session.log").string(), out = (dir / "out").string();
  const std::string bin = (fs::path(GROUNDED_BINARY_DIR) / "bin" / "grounded").string();
  const std::string g = graph("ch4_push.yaml");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(bin.c_str(), bin.c_str(), "run", g.c_str(), "--set", "trials=20", "--quiet", "--record", log.c_str(),
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the log has grown past its first frames, then kill without warning.
  for (int i = 0; i < 600 && (!fs::exists(log) || fs::file_size(log) < 16'000'000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the session ended before it was killed";
  const auto summary = scan_log(log);
  ASSERT_TRUE(summary.is_ok()) << summary.error().to_string();
  EXPECT_TRUE(summary->intact()) << "a killed writer must leave only whole records (and perhaps a cut last one)";
  EXPECT_FALSE(summary->complete);
  EXPECT_GT(summary->records, 10u);
}

}  // namespace
}  // namespace grounded
