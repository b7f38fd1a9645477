// hal.Session's own check of its params at validation (Contract::check_params): a misspelt
// protocol, object, block or behaviour field fails `grounded validate` at the param's line, and
// `run` before any node opens, so no session starts on a graph that would stop at its first trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_runner.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / "session_params_check";

// A session graph whose node takes the graph params `protocol`, `objects`, `blocks` and
// `behaviour_params` (line 7 of the file), so each test changes one with --set.
fs::path write_graph() {
  fs::create_directories(kDir);
  std::ofstream(kDir / "wave.yaml") << "protocol: wave\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\nlook_first: false\n"
                                       "sequence:\n  - {behaviour: wave, record: [proprio]}\n";
  std::ofstream(kDir / "g.yaml") << "graph: g\n"
                                    "params: {protocol: wave.yaml, objects: [], blocks: [], behaviour_params: []}\n"
                                    "nodes:\n"
                                    "  - id: session\n"
                                    "    type: hal.Session\n"
                                    "    params:\n"
                                    "      {protocol: \"${protocol}\", objects: \"${objects}\", blocks: \"${blocks}\", "
                                    "behaviour_params: \"${behaviour_params}\", progress: false}\n"
                                    "    outputs: {proprio: proprio}\n";
  return kDir / "g.yaml";
}

std::string errors_with(const std::string& param, const std::string& value) {
  LoadOptions options;
  if (!param.empty()) options.overrides.emplace_back(param, value);
  Diagnostics d;
  (void)load_and_validate(write_graph().string(), options, d);
  return d.to_string();
}

TEST(SessionParamsCheck, AGraphWithKnownNamesValidates) { EXPECT_EQ(errors_with("", ""), ""); }

TEST(SessionParamsCheck, AnUnknownBehaviourFieldFailsValidationAtItsLine) {
  const std::string e = errors_with("behaviour_params", "[wave.times=2, grasp_block.clear_hight=0.4]");
  EXPECT_NE(e.find("g.yaml:7:"), std::string::npos) << e;
  EXPECT_NE(e.find("node 'session': param 'behaviour_params': "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown behaviour field 'grasp_block.clear_hight'"), std::string::npos) << e;
  EXPECT_NE(e.find("(did you mean 'grasp_block.clear_height'"), std::string::npos) << e;
  EXPECT_EQ(e.find("wave.times=2"), std::string::npos) << e << " (a good field is not reported)";
}

TEST(SessionParamsCheck, EveryBadAssignmentIsReported) {
  const std::string e = errors_with("behaviour_params", "[shake.duraton_s=3, wave.times=2.5, nothing_like_it=1]");
  EXPECT_NE(e.find("'shake.duraton_s=3': unknown behaviour field 'shake.duraton_s' (did you mean 'shake.duration_s'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("'wave.times=2.5': expected a whole number of cycles"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown behaviour field 'nothing_like_it' (the fields: docs/hal.md)"), std::string::npos) << e;
  size_t reported = 0;
  for (size_t at = 0; (at = e.find("param 'behaviour_params'", at)) != std::string::npos; ++at) ++reported;
  EXPECT_EQ(reported, 3u) << e;
}

TEST(SessionParamsCheck, ABadBehaviourValueFailsValidation) {
  const std::string e = errors_with("behaviour_params", "[wave.times=2.5]");
  EXPECT_NE(e.find("param 'behaviour_params': "), std::string::npos) << e;
  EXPECT_NE(e.find("whole number of cycles"), std::string::npos) << e;
}

TEST(SessionParamsCheck, AnObjectOrBlockTheSetLacksIsTheSubsetsFault) {
  const std::string objects = errors_with("objects", "[red_bucket, red_buckt]");
  EXPECT_NE(objects.find("node 'session': param 'objects': "), std::string::npos) << objects;
  EXPECT_NE(objects.find("'red_buckt'"), std::string::npos) << objects;
  const std::string blocks = errors_with("blocks", "[small_blok]");
  EXPECT_NE(blocks.find("node 'session': param 'blocks': "), std::string::npos) << blocks;
  EXPECT_NE(blocks.find("'small_blok'"), std::string::npos) << blocks;
}

TEST(SessionParamsCheck, AProtocolThatDoesNotLoadFailsValidation) {
  const std::string shipped = errors_with("protocol", "ch44");
  EXPECT_NE(shipped.find("node 'session': param 'protocol': "), std::string::npos) << shipped;
  EXPECT_NE(shipped.find("ch44"), std::string::npos) << shipped;
  const std::string file = errors_with("protocol", "no_such_protocol.yaml");
  EXPECT_NE(file.find("param 'protocol': "), std::string::npos) << file;
  EXPECT_NE(file.find("no_such_protocol.yaml"), std::string::npos) << file;
}

// `run` validates first: the run stops before the session opens and says where.
TEST(SessionParamsCheck, RunStopsBeforeTheSessionStarts) {
  RunRequest req;
  req.graph_path = write_graph().string();
  req.output_dir = kDir / "out";
  req.load.overrides.emplace_back("behaviour_params", "[wave.period=2]");
  const RunOutcome out = run_graph_file(req);
  EXPECT_FALSE(out.ok());
  EXPECT_NE(out.diagnostics.to_string().find("g.yaml:7:"), std::string::npos) << out.diagnostics.to_string();
  EXPECT_NE(out.diagnostics.to_string().find("unknown behaviour field 'wave.period'"), std::string::npos)
      << out.diagnostics.to_string();
}

}  // namespace
}  // namespace grounded
