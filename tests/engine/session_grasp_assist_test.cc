// hal.Session's `grasp_assist` param (issue 5: "experiments must also run with it off"): the
// protocol's setting unless the graph says on or off, and the session's report counts the trials
// in which the sim's assist held something. One trial of chapter 5's block steps (grasp the block,
// carry it above the object, drop it), where the assist engages on the block's grasp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_runner.h"
#include "tests/test_dir.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The protocol file says `grasp_assist: <protocol_says>`; the node's param is the graph param
// `grasp_assist`, set with --set. The report reaches results.json through eval.Summary.
fs::path write_graph(bool protocol_says) {
  const fs::path dir = testing::test_dir();
  std::ofstream(dir / "drop.yaml") << "protocol: drop\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\n"
                                       "look_first: false\ngrasp_assist: "
                                    << (protocol_says ? "true" : "false")
                                    << "\nsequence:\n  - grasp_block\n  - position_above\n"
                                       "  - {behaviour: drop_block, record: [audio]}\n";
  std::ofstream(dir / "g.yaml") << "graph: g\n"
                                    "params: {grasp_assist: protocol}\n"
                                    "nodes:\n"
                                    "  - id: session\n"
                                    "    type: hal.Session\n"
                                    "    params: {protocol: drop.yaml, grasp_assist: \"${grasp_assist}\", progress: false}\n"
                                    "    outputs: {audio: audio, report: session}\n"
                                    "  - id: summary\n"
                                    "    type: eval.Summary\n"
                                    "    inputs: {in: [session]}\n";
  return dir / "g.yaml";
}

RunOutcome run(bool protocol_says, const std::string& node_says) {
  RunRequest req;
  req.graph_path = write_graph(protocol_says).string();
  req.output_dir = testing::test_dir() / ("out-" + std::to_string(protocol_says) + "-" + node_says);
  req.load.overrides.emplace_back("grasp_assist", node_says);
  return run_graph_file(req);
}

double assisted_trials(const RunOutcome& out) {
  EXPECT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  const auto& s = out.results_json["summary"];
  EXPECT_EQ(s["session_trials"].get<double>(), 1.0);
  return s["session_assisted_trials"].get<double>();
}

TEST(SessionGraspAssist, TheProtocolsSettingUnlessTheGraphSaysOnOrOff) {
  EXPECT_EQ(assisted_trials(run(true, "protocol")), 1.0) << "the assist holds the block on its way";
  EXPECT_EQ(assisted_trials(run(true, "off")), 0.0);
  EXPECT_EQ(assisted_trials(run(false, "protocol")), 0.0);
  EXPECT_EQ(assisted_trials(run(false, "on")), 1.0);
}

// By friction alone the sim's hand lifts no object by its rim (sim/README.md): a session whose
// every trial is skipped says so, rather than leave a node downstream to fail on no data.
TEST(SessionGraspAssist, ASessionThatRecordedNothingSaysWhy) {
  const fs::path dir = testing::test_dir();
  std::ofstream(dir / "grasp.yaml") << "protocol: grasp\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\n"
                                        "look_first: false\ngrasp_assist: false\ngrasp_retries: 0\nsequence:\n"
                                        "  - grasp_block\n  - position_above\n  - drop_block\n  - reach_object\n"
                                        "  - {behaviour: grasp_object, record: [audio]}\n  - lift_object\n";
  std::ofstream(dir / "nothing.yaml") << "graph: g\nnodes:\n  - id: session\n    type: hal.Session\n"
                                          "    params: {protocol: grasp.yaml, progress: false}\n"
                                          "    outputs: {audio: audio, report: session}\n";
  RunRequest req;
  req.graph_path = (dir / "nothing.yaml").string();
  req.output_dir = dir / "out-nothing";
  const RunOutcome out = run_graph_file(req);
  ASSERT_FALSE(out.ok());
  const std::string e = out.status ? out.diagnostics.to_string() : out.status.error().to_string();
  // A source has no input timestamp to name (not "before its first packet": it has emitted).
  EXPECT_THAT(e, HasSubstr("node 'session' (hal.Session): every one of the 1 trials was skipped after repeated "
                           "failed grasps"));
  EXPECT_THAT(e, HasSubstr("the sim's grasp assist is off"));
}

TEST(SessionGraspAssist, AnythingButProtocolOnOrOffFailsValidationAtItsLine) {
  LoadOptions options;
  options.overrides.emplace_back("grasp_assist", "true");
  Diagnostics d;
  (void)load_and_validate(write_graph(true).string(), options, d);
  EXPECT_THAT(d.to_string(), HasSubstr("g.yaml:6:"));
  EXPECT_THAT(d.to_string(),
              HasSubstr("param 'grasp_assist': wrong type: expected one of protocol, on, off, got boolean true"));
}

}  // namespace
}  // namespace grounded
