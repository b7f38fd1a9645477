// hal.Session's own check of its params at validation (Contract::check_params): a misspelt
// protocol, object, block or behaviour field fails `grounded validate` at the param's line, and
// `run` before any node opens, so no session starts on a graph that would stop at its first trial.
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
using ::testing::Not;

// A session graph whose node takes the graph params `protocol`, `objects`, `blocks`,
// `behaviour_params` and `trials` (line 7 of the file), so each test changes one with --set.
fs::path write_graph() {
  const fs::path dir = testing::test_dir();
  std::ofstream(dir / "wave.yaml") << "protocol: wave\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\nlook_first: false\n"
                                       "sequence:\n  - {behaviour: wave, record: [proprio]}\n";
  std::ofstream(dir / "g.yaml") << "graph: g\n"
                                    "params: {protocol: wave.yaml, objects: [], blocks: [], behaviour_params: [], trials: -1}\n"
                                    "nodes:\n"
                                    "  - id: session\n"
                                    "    type: hal.Session\n"
                                    "    params:\n"
                                    "      {protocol: \"${protocol}\", objects: \"${objects}\", blocks: \"${blocks}\", "
                                    "behaviour_params: \"${behaviour_params}\", trials: \"${trials}\", progress: false}\n"
                                    "    outputs: {proprio: proprio}\n";
  return dir / "g.yaml";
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
  EXPECT_THAT(e, HasSubstr("g.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("node 'session': param 'behaviour_params': "));
  EXPECT_THAT(e, HasSubstr("unknown behaviour field 'grasp_block.clear_hight'"));
  EXPECT_THAT(e, HasSubstr("(did you mean 'grasp_block.clear_height'"));
  EXPECT_THAT(e, Not(HasSubstr("wave.times=2")));  // a good field is not reported
}

TEST(SessionParamsCheck, EveryBadAssignmentIsReported) {
  const std::string e = errors_with("behaviour_params", "[shake.duraton_s=3, wave.times=2.5, nothing_like_it=1]");
  EXPECT_THAT(e, HasSubstr("'shake.duraton_s=3': unknown behaviour field 'shake.duraton_s' "
                           "(did you mean 'shake.duration_s'"));
  EXPECT_THAT(e, HasSubstr("'wave.times=2.5': expected a whole number of cycles"));
  EXPECT_THAT(e, HasSubstr("unknown behaviour field 'nothing_like_it' (the fields: docs/hal.md)"));
  size_t reported = 0;
  for (size_t at = 0; (at = e.find("param 'behaviour_params'", at)) != std::string::npos; ++at) ++reported;
  EXPECT_EQ(reported, 3u) << e;
}

// A value outside its field's domain (a negative duration, a negative lean) fails validation at
// the param's line, not in the session's first trial; a signed field takes a negative value.
TEST(SessionParamsCheck, AValueOutsideItsFieldsDomainFailsValidation) {
  const std::string e =
      errors_with("behaviour_params", "[shake.duration_s=-1, position_above.release_tilt=-0.1, drop_block.settle_s=0, "
                                      "move_right.distance=-0.1, shake.frequency_hz=0]");
  EXPECT_THAT(e, HasSubstr("g.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("'shake.duration_s=-1': must be > 0"));
  EXPECT_THAT(e, HasSubstr("'position_above.release_tilt=-0.1': must be >= 0"));
  EXPECT_THAT(e, HasSubstr("'shake.frequency_hz=0': must be > 0"));
  EXPECT_THAT(e, Not(HasSubstr("settle_s")));
  EXPECT_THAT(e, Not(HasSubstr("move_right.distance")));
}

// No trial at all fails validation at the count, not at the graph's first learner (a SOM with no
// columns); a protocol file asking for none fails at its field.
TEST(SessionParamsCheck, NoTrialsAtAllFailsValidation) {
  const std::string e = errors_with("trials", "0");
  EXPECT_THAT(e, HasSubstr("g.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("node 'session': param 'trials': 0 interactions per object: a session needs at least 1"));
  EXPECT_EQ(errors_with("trials", "2"), "");
  std::ofstream(testing::test_dir() / "none.yaml") << "protocol: none\nobjects: ch5\ntrials: 0\n"
                                                       "sequence:\n  - {behaviour: wave, record: [proprio]}\n";
  const std::string file = errors_with("protocol", "none.yaml");
  EXPECT_THAT(file, HasSubstr("param 'protocol': "));
  EXPECT_THAT(file, HasSubstr("none.yaml:3:"));
  EXPECT_THAT(file, HasSubstr("trials"));
  EXPECT_THAT(file, HasSubstr("must be >= 1"));
}

TEST(SessionParamsCheck, AnObjectOrBlockTheSetLacksIsTheSubsetsFault) {
  const std::string objects = errors_with("objects", "[red_bucket, red_buckt]");
  EXPECT_THAT(objects, HasSubstr("node 'session': param 'objects': "));
  EXPECT_THAT(objects, HasSubstr("'red_buckt'"));
  const std::string blocks = errors_with("blocks", "[small_blok]");
  EXPECT_THAT(blocks, HasSubstr("node 'session': param 'blocks': "));
  EXPECT_THAT(blocks, HasSubstr("'small_blok'"));
}

TEST(SessionParamsCheck, AProtocolThatDoesNotLoadFailsValidation) {
  const std::string shipped = errors_with("protocol", "ch44");
  EXPECT_THAT(shipped, HasSubstr("node 'session': param 'protocol': "));
  EXPECT_THAT(shipped, HasSubstr("ch44"));
  const std::string file = errors_with("protocol", "no_such_protocol.yaml");
  EXPECT_THAT(file, HasSubstr("param 'protocol': "));
  EXPECT_THAT(file, HasSubstr("no_such_protocol.yaml"));
}

// `run` validates first: the run stops before the session opens and says where.
TEST(SessionParamsCheck, RunStopsBeforeTheSessionStarts) {
  RunRequest req;
  req.graph_path = write_graph().string();
  req.output_dir = testing::test_dir() / "out";
  req.load.overrides.emplace_back("behaviour_params", "[wave.period=2]");
  const RunOutcome out = run_graph_file(req);
  EXPECT_FALSE(out.ok());
  const std::string e = out.diagnostics.to_string();
  EXPECT_THAT(e, HasSubstr("g.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("unknown behaviour field 'wave.period'"));
}

}  // namespace
}  // namespace grounded
