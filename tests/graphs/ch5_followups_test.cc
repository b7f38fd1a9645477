// Chapter 5's follow-up graphs end to end: ch5_multimodal runs once at a tiny size and saves
// its data sets; ch5_experience and ch5_robustness then run on its folder without simulating or
// aligning again. The checks are coarse but each fails when a link of the chain breaks: data
// that are not saved or not read back, matrices that come back different (the outcome classes
// of the follow-ups' full run must be the original run's), a check (c) that is not the original
// run's, a curve whose all-the-data point is not the full run.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/graph_runner.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp = fs::path(GROUNDED_BINARY_DIR) / "test-tmp";

RunOutcome run(const std::string& graph, const std::string& out, std::vector<std::pair<std::string, std::string>> sets) {
  RunRequest req;
  req.graph_path = (fs::path(GROUNDED_SOURCE_DIR) / "graphs" / graph).string();
  req.output_dir = kTmp / out;
  req.load.overrides = std::move(sets);
  return run_graph_file(req);
}

std::string errors(const RunOutcome& o) {
  return o.diagnostics.to_string() + (o.status ? "" : o.status.error().to_string());
}

const char* kBehaviours[] = {"drop_block", "grasp_object", "move_right", "shake", "flip", "drop_object"};

// ctest runs every test case in a process of its own, so the chapter run and the checks that
// need it are one test (the chapter run is the expensive part).
void check_saved_data_sets(const RunOutcome& original) {
  const fs::path data = original.output_dir / "data";
  for (const char* b : kBehaviours)
    for (const char* m : {"audio", "vision"}) {
      EXPECT_TRUE(fs::exists(data / ("similarity_" + std::string(b) + "_" + m + ".grlog"))) << b << "/" << m;
      EXPECT_TRUE(fs::exists(data / ("occurrence_" + std::string(b) + "_" + m + ".csv"))) << b << "/" << m;
    }
  EXPECT_TRUE(fs::exists(data / "truth.csv"));
  EXPECT_TRUE(fs::exists(data / "unified.csv"));
}

void check_experience(const RunOutcome& original) {
  const RunOutcome out = run("ch5_experience.yaml", "ch5-experience",
                             {{"data", original.output_dir.string()}, {"per_object", "[1, 2, 10]"}, {"repeats", "3"}, {"order_repeats", "4"}});
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& s = out.results_json["summary"];
  EXPECT_EQ(out.results_json["provenance"]["sim_s"].get<double>(), 0.0) << "nothing is simulated again";
  EXPECT_EQ(s["per_object"], nlohmann::json({1, 2})) << "10 is more than the run recorded";
  ASSERT_EQ(s["combination_names"].size(), 12u);
  for (const auto& name : s["combination_names"]) {
    const std::string key = name.get<std::string>();
    // The outcome classes of all the data, in recorded order, are the original run's: the same
    // matrices came back (the normalised cut has no randomness).
    std::string node = "outcomes_" + key;
    node[node.find('/')] = '_';
    EXPECT_EQ(s["full"]["combinations"][key]["outcome_classes"], original.results_json["results"][node]["k"]) << key;
    const auto& curve = s["curve"]["combinations"][key];
    ASSERT_EQ(curve["mean"].size(), 2u) << key;
    EXPECT_DOUBLE_EQ(curve["mean"][1].get<double>(), s["full"]["combinations"][key]["information_gain"].get<double>())
        << key << ": N = 2 is all the data, every draw is the full run";
    EXPECT_DOUBLE_EQ(curve["sd"][1].get<double>(), 0.0) << key;
    EXPECT_EQ(s["order"]["combinations"][key]["information_gain"].size(), 4u) << key;
  }
  EXPECT_EQ(s["curve"]["unified"]["matches_full"][1], 3);
  EXPECT_TRUE(s["full"]["unified"].contains("matches_reference")) << "the run's unified categorisation is read";
  EXPECT_GE(s["full"]["unified"]["clusters"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(out.output_dir / "experience.csv"));
  EXPECT_TRUE(fs::exists(out.output_dir / "order_dependence.csv"));
}

void check_robustness(const RunOutcome& original) {
  const RunOutcome out =
      run("ch5_robustness.yaml", "ch5-robustness", {{"data", original.output_dir.string()}, {"repeats", "3"}, {"skewed_keep", "1"}});
  ASSERT_TRUE(out.ok()) << errors(out);
  const auto& s = out.results_json["summary"];
  EXPECT_EQ(out.results_json["provenance"]["sim_s"].get<double>(), 0.0);
  ASSERT_EQ(s["skewed"]["runs"].size(), 3u);
  for (const auto& r : s["skewed"]["runs"]) {
    EXPECT_EQ(r["kept"].size(), 1u) << "one of the two non-containers";
    EXPECT_LE(r["labels"].size(), 3u) << "the other one is left out";
  }
  ASSERT_EQ(s["removed"]["runs"].size(), 3u);
  for (const auto& r : s["removed"]["runs"]) EXPECT_EQ(r["removed"].size(), 12u) << "each combination loses two objects";
  const int equal = s["skewed"]["equal_to_full"].get<int>() + s["removed"]["equal_to_full"].get<int>();
  EXPECT_TRUE(equal >= 0 && equal <= 6);
  // (c) reads the saved occurrence tables and clusters them with the original run's node ids and
  // seeds: the original run's result, object for object.
  const auto& theirs = original.results_json["summary"]["concatenated"];
  EXPECT_EQ(s["concatenated"]["misclassified"], theirs["misclassified"]);
  EXPECT_DOUBLE_EQ(s["concatenated"]["information_gain"].get<double>(), theirs["information_gain"].get<double>());
  EXPECT_TRUE(fs::exists(out.output_dir / "robustness.csv"));

  // Check (a) on data of too few non-containers: the param and both counts are named.
  const RunOutcome few = run("ch5_robustness.yaml", "ch5-robustness-few",
                             {{"data", original.output_dir.string()}, {"repeats", "3"}, {"skewed_keep", "3"}});
  ASSERT_FALSE(few.ok());
  EXPECT_NE(errors(few).find("skewed_keep: 3 non-container objects to keep, but the data has 2"), std::string::npos)
      << errors(few);
}

TEST(Ch5FollowUps, RunOnTheDataSetsAChapterRunSaved) {
  // 2 containers, their flipped twins, 2 trials each.
  const RunOutcome original = run("ch5_multimodal.yaml", "ch5-followups",
                                  {{"trials", "2"},
                                   {"objects", "[red_bucket, red_bucket/flipped, styrofoam_bucket, styrofoam_bucket/flipped]"}});
  ASSERT_TRUE(original.ok()) << errors(original);
  {
    SCOPED_TRACE("the chapter run's data/ folder");
    check_saved_data_sets(original);
  }
  {
    SCOPED_TRACE("ch5_experience");
    check_experience(original);
  }
  {
    SCOPED_TRACE("ch5_robustness");
    check_robustness(original);
  }
}

TEST(Ch5FollowUps, AMissingRunFolderIsNamed) {
  const RunOutcome out = run("ch5_robustness.yaml", "ch5-robustness-missing", {{"data", (kTmp / "no-such-run").string()}});
  ASSERT_FALSE(out.ok());
  EXPECT_NE(errors(out).find("no-such-run"), std::string::npos) << errors(out);
}

}  // namespace
}  // namespace grounded
