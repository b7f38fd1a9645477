// Chapter 5's follow-up nodes through the engine: a first graph aligns state
// sequences and saves the similarity matrices (io.WriteData) and the truth
// (eval.WriteTruth); a second reads them back (io.ReadSimilarity, io.ReadTruth)
// and runs eval.Experience / eval.Robustness on them, as ch5_experience.yaml and
// ch5_robustness.yaml do with a ch5_multimodal run's folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/record_log.h"
#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded::eval {
namespace {

namespace fs = std::filesystem;
using testing::failure_text;
using testing::results;
using testing::run_graph;

// 6 objects x 8 trials. Containers mostly give the outcome "0 0 1 1 1 0", non-containers
// mostly "3 3 3 3 3 3"; every fourth trial goes the other way. The second combination's
// sequences are the same with a twist in one state, so both separate the classes.
std::string sequences(bool twist) {
  std::ostringstream s;
  const char* objects[] = {"box", "box/flipped", "pot", "pot/flipped", "cup", "cup/flipped"};
  for (int t = 0; t < 8; ++t)
    for (int o = 0; o < 6; ++o) {
      const bool container = o % 2 == 0;
      const bool usual = t % 4 != 3;
      s << objects[o] << "/" << t << ": "
        << ((container == usual) ? (twist ? "0 0 1 1 2 0" : "0 0 1 1 1 0") : "3 3 3 3 3 3") << "\n";
    }
  return s.str();
}

const char* kTruth =
    "item,class\nbox,container\nbox/flipped,non-container\npot,container\npot/flipped,non-container\n"
    "cup,container\ncup/flipped,non-container\n";

fs::path out_dir(const std::string& name) { return fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / "nodes" / name / "out"; }

// The first graph: sequences -> seq.Align -> io.WriteData, and the truth saved as CSV.
RunOutcome save_run(const std::string& name) {
  return run_graph(name,
                   "graph: save\nnodes:\n"
                   "  - {id: seq_a, type: io.ReadSequences, params: {path: a.txt}, outputs: {sequences: seq_a}}\n"
                   "  - {id: seq_b, type: io.ReadSequences, params: {path: b.txt}, outputs: {sequences: seq_b}}\n"
                   "  - {id: align_a, type: seq.Align, params: {grid: [2, 2]}, inputs: {sequences: seq_a},"
                   " outputs: {similarity: sim_a}}\n"
                   "  - {id: align_b, type: seq.Align, params: {grid: [2, 2]}, inputs: {sequences: seq_b},"
                   " outputs: {similarity: sim_b}}\n"
                   "  - {id: save_a, type: io.WriteData, params: {path: data/a.grlog}, inputs: {in: [sim_a]}}\n"
                   "  - {id: save_b, type: io.WriteData, params: {path: data/b.grlog}, inputs: {in: [sim_b]}}\n"
                   "  - {id: save_both, type: io.WriteData, params: {path: data/both.grlog}, inputs: {in: [sim_a, sim_b]}}\n"
                   "  - {id: ncut, type: cluster.NormalizedCut, inputs: {similarity: sim_a}, outputs: {labels: outcomes}}\n"
                   "  - {id: write_outcomes, type: io.WriteCsv, params: {path: outcomes.csv}, inputs: {in: outcomes}}\n"
                   "  - {id: truth, type: io.ReadTruth, params: {path: truth.csv}, outputs: {truth: truth}}\n"
                   "  - {id: save_truth, type: eval.WriteTruth, params: {path: data/truth.csv}, inputs: {truth: truth}}\n",
                   {{"a.txt", sequences(false)}, {"b.txt", sequences(true)}, {"truth.csv", kTruth}});
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Reads the saved matrices of `saved` (absolute paths) and the saved truth; `study` is the node under test.
std::string read_back_graph(const fs::path& saved, const std::string& study) {
  const std::string d = (saved / "data").string();
  return "graph: follow_up\nnodes:\n"
         "  - {id: read_a, type: io.ReadSimilarity, params: {path: " + d + "/a.grlog}, outputs: {similarity: similarity.a}}\n"
         "  - {id: read_b, type: io.ReadSimilarity, params: {path: " + d + "/b.grlog}, outputs: {similarity: similarity.b}}\n"
         "  - {id: truth, type: io.ReadTruth, params: {path: " + d + "/truth.csv}, outputs: {truth: truth}}\n" + study;
}

TEST(SavedData, AlignedMatricesReadBackExactlyAndTheTruthToo) {
  const RunOutcome saved = save_run("followup_save");
  ASSERT_TRUE(saved.ok()) << failure_text(saved);
  EXPECT_EQ(results(saved)["save_a"]["records"], 1);
  EXPECT_EQ(results(saved)["save_both"]["records"], 2);
  EXPECT_EQ(text_of(out_dir("followup_save") / "data/truth.csv"), kTruth) << "eval.WriteTruth writes what io.ReadTruth read";

  // The file is a record log: one SimilarityMatrix with the 48 items' names.
  auto reader = LogReader::open((out_dir("followup_save") / "data/a.grlog").string());
  ASSERT_TRUE(reader.is_ok());
  EXPECT_EQ(reader->header()["streams"][0]["name"], "sim_a");
  auto rec = reader->next();
  ASSERT_TRUE(rec.is_ok() && rec->has_value());
  EXPECT_EQ((*rec)->type, "SimilarityMatrix");

  // Read back, the matrix gives the same outcome classes as the one it was saved from.
  const RunOutcome back = run_graph(
      "followup_read", read_back_graph(out_dir("followup_save"),
                                       "  - {id: ncut, type: cluster.NormalizedCut, inputs: {similarity: similarity.a}, outputs: {labels: outcomes}}\n"
                                       "  - {id: write_outcomes, type: io.WriteCsv, params: {path: outcomes.csv}, inputs: {in: outcomes}}\n"
                                       "  - {id: sink, type: eval.WriteTruth, params: {path: t.csv}, inputs: {truth: truth}}\n"
                                       "  - {id: read_both, type: io.ReadSimilarity, params: {path: " +
                                           (out_dir("followup_save") / "data/both.grlog").string() +
                                           ", stream: sim_b}, outputs: {similarity: b_again}}\n"
                                           "  - {id: ncut_b, type: cluster.NormalizedCut, inputs: {similarity: b_again}}\n"));
  ASSERT_TRUE(back.ok()) << failure_text(back);
  EXPECT_EQ(results(back)["read_a"]["items"], 48);
  EXPECT_EQ(results(back)["read_both"]["stream"], "sim_b");
  const std::string outcomes = text_of(out_dir("followup_read") / "outcomes.csv");
  EXPECT_EQ(outcomes, text_of(out_dir("followup_save") / "outcomes.csv"));
  EXPECT_NE(outcomes.find("box/flipped/3,"), std::string::npos) << "items keep their <object>/<trial> names";
}

TEST(SavedData, ReaderErrorsNameTheFileAndTheStreams) {
  ASSERT_TRUE(save_run("followup_save_errors").ok());
  const fs::path data = out_dir("followup_save_errors") / "data";
  const auto reading = [&](const std::string& params) {
    return run_graph("followup_read_errors",
                     "graph: r\nnodes:\n  - {id: read, type: io.ReadSimilarity, params: {" + params +
                         "}, outputs: {similarity: s}}\n  - {id: ncut, type: cluster.NormalizedCut, inputs: {similarity: s}}\n");
  };
  const RunOutcome missing = reading("path: " + (data / "nope.grlog").string());
  EXPECT_NE(failure_text(missing).find("no data file"), std::string::npos) << failure_text(missing);
  const RunOutcome two = reading("path: " + (data / "both.grlog").string());
  EXPECT_NE(failure_text(two).find("streams 'sim_a', 'sim_b': set 'stream'"), std::string::npos) << failure_text(two);
  const RunOutcome wrong = reading("path: " + (data / "both.grlog").string() + ", stream: sim_c");
  EXPECT_NE(failure_text(wrong).find("holds no SimilarityMatrix on stream 'sim_c'"), std::string::npos)
      << failure_text(wrong);
}

TEST(ExperienceNode, CurvesOverCappedNAndOrderDependenceFromSavedMatrices) {
  ASSERT_TRUE(save_run("followup_save_exp").ok());
  const std::string study =
      "  - {id: summary, type: eval.Experience, params: {per_object: [2, 4, 8, 20], repeats: 5, order_repeats: 6,"
      " categories_max: 2},"
      " inputs: {similarity: [\"similarity.*\"], truth: truth}, outputs: {curve: curve, order: order}}\n"
      "  - {id: write_curve, type: io.WriteCsv, params: {path: curve.csv}, inputs: {in: curve}}\n";
  const RunOutcome out = run_graph("followup_experience", read_back_graph(out_dir("followup_save_exp"), study));
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& s = out.results_json["summary"];
  EXPECT_EQ(s["per_object"], nlohmann::json({2, 4, 8})) << "20 is more than any object has";
  EXPECT_EQ(s["combination_names"], nlohmann::json({"a", "b"}));
  EXPECT_DOUBLE_EQ(s["full"]["unified"]["information_gain"].get<double>(), 1.0) << s["full"].dump(1);
  for (const char* c : {"a", "b"}) {
    const auto& curve = s["curve"]["combinations"][c];
    ASSERT_EQ(curve["mean"].size(), 3u) << c;
    // N = 8 is all of every object's data, in recorded order: every draw is the full run.
    EXPECT_DOUBLE_EQ(curve["mean"][2].get<double>(), s["full"]["combinations"][c]["information_gain"].get<double>());
    EXPECT_DOUBLE_EQ(curve["sd"][2].get<double>(), 0.0);
    for (const auto& m : curve["mean"]) EXPECT_TRUE(m.get<double>() >= 0.0 && m.get<double>() <= 1.0 + 1e-12);
    EXPECT_EQ(s["order"]["combinations"][c]["information_gain"].size(), 6u);
  }
  EXPECT_EQ(s["curve"]["unified"]["matches_full"][2], 5);
  const int matches = s["order"]["unified"]["matches_original"].get<int>();
  EXPECT_TRUE(matches >= 0 && matches <= 6);
  EXPECT_EQ(testing::results(out)["write_curve"]["files"][0], "curve.csv");

  // The same on two threads, bit for bit.
  RunRequest req;
  req.graph_path = (fs::path(GROUNDED_BINARY_DIR) / "test-tmp/nodes/followup_experience/graph.yaml").string();
  req.output_dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp/nodes/followup_experience/out2";
  req.threads = 2;
  const RunOutcome two = run_graph_file(req);
  ASSERT_TRUE(two.ok()) << failure_text(two);
  EXPECT_EQ(two.results_json["summary"], s);
}

TEST(RobustnessNode, SkewedSetsAndMissingDataComparedWithTheFullRun) {
  ASSERT_TRUE(save_run("followup_save_rob").ok());
  const std::string study =
      "  - {id: concat, type: io.ReadCsv, params: {path: concat.csv}, outputs: {table: concat}}\n"
      "  - {id: summary, type: eval.Robustness, params: {repeats: 4, skewed_keep: 1, categories_max: 2},"
      " inputs: {similarity: [\"similarity.*\"], truth: truth, concatenated: concat}, outputs: {runs: runs}}\n";
  const fs::path dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp/nodes/followup_robustness";
  const RunOutcome out = run_graph(
      "followup_robustness", read_back_graph(out_dir("followup_save_rob"), study),
      {{"concat.csv", "item,label\nbox,0\nbox/flipped,1\npot,1\npot/flipped,1\ncup,0\ncup/flipped,1\n"}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& s = out.results_json["summary"];
  ASSERT_EQ(s["skewed"]["runs"].size(), 4u);
  for (const auto& run : s["skewed"]["runs"]) {
    ASSERT_EQ(run["kept"].size(), 1u) << "one of the three non-containers";
    EXPECT_EQ(run["labels"].size(), 4u) << "the containers and the kept non-container are categorised";
    EXPECT_TRUE(run["equals_full"].get<bool>()) << "well separated data: " << run.dump();
  }
  EXPECT_EQ(s["skewed"]["equal_to_full"], 4);
  ASSERT_EQ(s["removed"]["runs"].size(), 4u);
  for (const auto& run : s["removed"]["runs"]) {
    for (const char* c : {"a", "b"}) ASSERT_EQ(run["removed"][c].size(), 2u) << "one object of each class";
    size_t gone_everywhere = 0;  // an object both combinations lost is left unlabelled
    for (const auto& o : run["removed"]["a"])
      gone_everywhere += std::count(run["removed"]["b"].begin(), run["removed"]["b"].end(), o);
    EXPECT_EQ(run["labels"].size(), 6u - gone_everywhere) << run.dump();
  }
  EXPECT_EQ(s["removed"]["misclassified_counts"].size(), 4u);
  // (c) is scored as it came: one container in the non-containers' cluster.
  EXPECT_EQ(s["concatenated"]["misclassified"], nlohmann::json({"pot"}));
  EXPECT_EQ(s["full"]["unified"]["misclassified_count"], 0);
}

}  // namespace
}  // namespace grounded::eval
