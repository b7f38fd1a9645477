// Replay as the robot (issue 6): a session recorded with --record keeps its motion commands
// (hal.Session's `commands` stream); a replay runs the protocol and behaviours again against the
// `replay` binding and compares every command. Through a graph, on a one-trial protocol that
// renders nothing (grasp block, position above, drop block recorded with audio and proprio).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_runner.h"
#include "engine/record_log.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

// One folder per process: ctest runs each test in its own process, in parallel, and every process
// records its own log in SetUpTestSuite (a shared folder let one test read another's half-written log).
fs::path dir() {
  return fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / ("session_replay-" + std::to_string(::getpid()));
}

std::string text_of(const RunOutcome& o) {
  return o.diagnostics.to_string() + (o.status ? "" : o.status.error().to_string());
}

RunOutcome run(const std::string& out, std::vector<std::pair<std::string, std::string>> sets = {},
               std::optional<std::string> record = {}, std::optional<std::string> replay = {},
               bool allow_divergence = false, std::vector<std::string> record_streams = {}) {
  RunRequest req;
  req.graph_path = (dir() / "g.yaml").string();
  req.output_dir = dir() / out;
  req.load.overrides = std::move(sets);
  req.record_path = std::move(record);
  req.record_streams = std::move(record_streams);
  req.replay_path = std::move(replay);
  req.allow_divergence = allow_divergence;
  return run_graph_file(req);
}

class SessionReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    std::ofstream(dir() / "tiny.yaml") << "protocol: tiny\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\n"
                                          "look_first: false\ngrasp_retries: 0\nsequence:\n  - grasp_block\n"
                                          "  - position_above\n  - {behaviour: drop_block, record: [audio, proprio]}\n";
    std::ofstream(dir() / "g.yaml")
        << "graph: tiny_session\nparams:\n  trials: 1\n  objects: []\n  behaviour_params: []\nnodes:\n"
           "  - id: session\n    type: hal.Session\n"
           "    params: {protocol: tiny.yaml, trials: \"${trials}\", objects: \"${objects}\",\n"
           "             behaviour_params: \"${behaviour_params}\", progress: false}\n"
           "    outputs: {audio: audio, proprio: proprio, interaction: interaction, report: report,\n"
           "              interaction_truth: interactions, commands: commands}\n"
           "  - {id: summary, type: eval.Summary, inputs: {in: [report, interactions]}}\n"
           "  - {id: write_proprio, type: io.WriteCsv, params: {path: proprio.csv}, inputs: {in: proprio}}\n";
    recorded_ = new RunOutcome(run("rec", {}, log()));
  }
  static void TearDownTestSuite() {
    delete recorded_;
    fs::remove_all(dir());
  }
  static std::string log() { return (dir() / "rec.log").string(); }
  static RunOutcome* recorded_;
};
RunOutcome* SessionReplay::recorded_ = nullptr;

TEST_F(SessionReplay, RecordThenReplayGivesTheSameResultsAndMatchingCommands) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const RunOutcome replayed = run("replay", {}, {}, log());
  ASSERT_TRUE(replayed.ok()) << text_of(replayed);
  EXPECT_EQ(strip_provenance(recorded_->results_json), strip_provenance(replayed.results_json));
  const auto& check = replayed.results_json["provenance"]["replay_commands"]["session"];
  EXPECT_TRUE(check["compared"].get<bool>()) << check.dump();
  EXPECT_TRUE(check["matched"].get<bool>()) << check.dump();
  EXPECT_GT(check["commands"].get<int>(), 10) << check.dump();
  EXPECT_EQ(check["trials"].get<int>(), 1);
  EXPECT_EQ(check["interactions"].get<int>(), 1);
}

TEST_F(SessionReplay, AChangedBehaviourParamIsADivergenceNamingIt) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const RunOutcome r = run("settle", {{"behaviour_params", "[drop_block.settle_s=1.0]"}}, {}, log());
  ASSERT_FALSE(r.ok());
  const std::string e = text_of(r);
  for (const char* part : {"rec.log", "node 'session'", "motion commands diverge from the recording",
                           "trial 0 of red_bucket (small_block), behaviour drop_block, session time",
                           "wait duration_s: recorded 1.5, now 1 (tolerance 1e-09 s)", "behaviour_params (recorded [], now",
                           "--allow-divergence"})
    EXPECT_NE(e.find(part), std::string::npos) << part << "\n" << e;
  const auto& check = r.results_json["provenance"]["replay_commands"]["session"];
  EXPECT_FALSE(check["matched"].get<bool>());
  EXPECT_EQ(check["divergence"]["field"], "duration_s");
  EXPECT_EQ(check["divergence"]["recorded_command"]["behaviour"], "drop_block");
  EXPECT_EQ(check["divergence"]["recorded_command"]["command"], "wait");
  EXPECT_TRUE(r.results_json.contains("error"));
}

TEST_F(SessionReplay, AllowDivergenceRunsOnTheRecordedStreamsAndSaysSo) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const RunOutcome r = run("allowed", {{"behaviour_params", "[position_above.move_s=2]"}}, {}, log(), true);
  ASSERT_TRUE(r.ok()) << text_of(r);
  const auto& check = r.results_json["provenance"]["replay_commands"]["session"];
  EXPECT_TRUE(check["compared"].get<bool>());
  EXPECT_FALSE(check["matched"].get<bool>());
  EXPECT_EQ(check["divergence"]["recorded_command"]["behaviour"], "position_above");
  // The graph ran on the recording, so its results are the recording's (the params differ in provenance only).
  nlohmann::json a = strip_provenance(recorded_->results_json), b = strip_provenance(r.results_json);
  EXPECT_EQ(a, b);
}

TEST_F(SessionReplay, ASeedATrialCountOrAnotherObjectDiverges) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const RunOutcome seed = [&] {
    RunRequest req;
    req.graph_path = (dir() / "g.yaml").string();
    req.output_dir = dir() / "seed";
    req.replay_path = log();
    req.load.seed = 12345;
    return run_graph_file(req);
  }();
  ASSERT_FALSE(seed.ok());
  EXPECT_NE(text_of(seed).find("reset_trial seed: recorded "), std::string::npos) << text_of(seed);
  EXPECT_NE(text_of(seed).find("the graph seed (recorded "), std::string::npos) << text_of(seed);

  const RunOutcome more = run("trials", {{"trials", "2"}}, {}, log());
  ASSERT_FALSE(more.ok());
  EXPECT_NE(text_of(more).find("the replay issued reset_trial (trial 1 of red_bucket (small_block)"), std::string::npos)
      << text_of(more);
  EXPECT_NE(text_of(more).find("after the recording's last command"), std::string::npos) << text_of(more);

  const RunOutcome other = run("object", {{"objects", "[green_bucket]"}}, {}, log());
  ASSERT_FALSE(other.ok());
  EXPECT_NE(text_of(other).find("reset_trial object|block: recorded red_bucket|small_block, now green_bucket|small_block"),
            std::string::npos)
      << text_of(other);
}

TEST_F(SessionReplay, ADamagedLogIsAClearErrorNamingTheFile) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const auto size = fs::file_size(log());
  // Cut inside the first data frame (the audio, written before the commands): nothing to compare.
  const fs::path cut = dir() / "cut.log";
  fs::copy_file(log(), cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, size / 3);
  const RunOutcome c = run("cut", {}, {}, cut.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(text_of(c).find(cut.string()), std::string::npos) << text_of(c);

  // A two-trial session killed during its second trial: the replay of its whole records runs
  // the second trial past the end of the recording, and says where the log was cut.
  const std::string two = (dir() / "two.log").string();
  ASSERT_TRUE(run("rec-two", {{"trials", "2"}}, two).ok());
  uint64_t second_chunk = 0;
  {
    auto reader = LogReader::open(two);
    ASSERT_TRUE(reader) << reader.error().to_string();
    const auto& streams = reader->header()["streams"];
    int chunks = 0;
    while (true) {
      auto rec = reader->next();
      ASSERT_TRUE(rec) << rec.error().to_string();
      if (!rec->has_value()) break;
      if (streams[(*rec)->stream]["name"] == "commands" && ++chunks == 2) second_chunk = reader->last_record_offset();
    }
    ASSERT_GT(second_chunk, 0u) << "the second trial's commands are a chunk of their own";
  }
  fs::resize_file(two, second_chunk + 20);
  // Without the flag the streams the session emits at its end are missing, named.
  const RunOutcome t = run("two-cut", {{"trials", "2"}}, {}, two);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(text_of(t).find("stream 'interactions' is not in " + two), std::string::npos) << text_of(t);
  // With it the whole records replay, and provenance says where the comparison stopped and why.
  const RunOutcome a = run("two-cut-allowed", {{"trials", "2"}}, {}, two, true);
  const auto& check = a.results_json["provenance"]["replay_commands"]["session"];
  ASSERT_TRUE(check.is_object()) << a.results_json.dump(1) << text_of(a);
  EXPECT_FALSE(check["matched"].get<bool>());
  const std::string m = check["message"].get<std::string>();
  for (const std::string& part : std::vector<std::string>{"the replay issued reset_trial (trial 1 of red_bucket",
                                                          "the log was cut at byte " + std::to_string(second_chunk)})
    EXPECT_NE(m.find(part), std::string::npos) << part << "\n" << m;

  // One flipped byte in the middle of a frame: the reader names the file and the frame's offset.
  const fs::path bad = dir() / "corrupt.log";
  fs::copy_file(log(), bad, fs::copy_options::overwrite_existing);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(size / 2));
    f.put('\x5a');
  }
  const RunOutcome b = run("corrupt", {}, {}, bad.string());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(text_of(b).find(bad.string() + ": error: corrupt log at byte offset"), std::string::npos) << text_of(b);
}

TEST_F(SessionReplay, ALogWithoutCommandsSaysSoAndReplaysOnlyWhenAllowed) {
  ASSERT_TRUE(recorded_->ok()) << text_of(*recorded_);
  const std::string old_log = (dir() / "no-commands.log").string();
  const RunOutcome rec = run("rec-old", {}, old_log, {}, false,
                             {"audio", "proprio", "interaction", "report", "interactions"});
  ASSERT_TRUE(rec.ok()) << text_of(rec);
  // A log recorded before the commands were logged: a clear error, or with --allow-divergence
  // the recorded streams without the comparison, said in provenance.
  const RunOutcome r = run("old", {}, {}, old_log);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(text_of(r).find("stream 'commands' is not in " + old_log), std::string::npos) << text_of(r);
  EXPECT_NE(text_of(r).find("--allow-divergence"), std::string::npos) << text_of(r);
  const RunOutcome allowed = run("old-allowed", {}, {}, old_log, true);
  ASSERT_TRUE(allowed.ok()) << text_of(allowed);
  const auto& check = allowed.results_json["provenance"]["replay_commands"]["session"];
  EXPECT_FALSE(check["compared"].get<bool>());
  EXPECT_NE(check["message"].get<std::string>().find("holds no motion commands"), std::string::npos) << check.dump();
  EXPECT_EQ(strip_provenance(recorded_->results_json), strip_provenance(allowed.results_json));
}

}  // namespace
}  // namespace grounded
