// The graph's `hal:` section (issue 8): what the robot nodes run on. `grounded run --hal BINDING`
// replaces its binding (LoadOptions::hal_binding), which then reaches results.json provenance and
// the nodes (Context::hal).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_loader.h"
#include "engine/graph_runner.h"

namespace grounded {
namespace {

const char* kGraph = "graph: g\nhal: {binding: sim, note: kept}\nnodes: []\n";

TEST(HalSection, TheGraphsBindingUnlessTheCommandLineGivesOne) {
  Diagnostics d;
  const GraphSpec as_written = load_graph_text(kGraph, "g.yaml", {}, d);
  EXPECT_EQ(as_written.hal, nlohmann::json({{"binding", "sim"}, {"note", "kept"}}));
  LoadOptions o;
  o.hal_binding = "wam:emulated";
  const GraphSpec overridden = load_graph_text(kGraph, "g.yaml", o, d);
  EXPECT_EQ(overridden.hal, nlohmann::json({{"binding", "wam:emulated"}, {"note", "kept"}}));
  const GraphSpec without = load_graph_text("graph: g\nnodes: []\n", "g.yaml", o, d);
  EXPECT_EQ(without.hal, nlohmann::json({{"binding", "wam:emulated"}}));
  EXPECT_EQ(without.expanded()["hal"]["binding"], "wam:emulated");
}

TEST(HalSection, MustBeAMapping) {
  Diagnostics d;
  (void)load_graph_text("graph: g\nhal: sim\nnodes: []\n", "g.yaml", {}, d);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.to_string().find("g.yaml:2:"), std::string::npos) << d.to_string();
  EXPECT_NE(d.to_string().find("hal: expected a mapping such as {binding: sim}"), std::string::npos) << d.to_string();
}

// The session node runs on the binding the run chose: a one-trial wave (proprioception only) on
// wam:emulated, through the driver and the emulated bus; an unknown binding names itself.
namespace fs = std::filesystem;

RunOutcome run_wave(const std::string& graph_hal, std::optional<std::string> cli_binding) {
  const fs::path dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp" / "hal_section";
  fs::create_directories(dir);
  std::ofstream(dir / "wave.yaml") << "protocol: wave\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\nlook_first: false\n"
                                      "sequence:\n  - {behaviour: wave, record: [proprio]}\n";
  std::ofstream(dir / "g.yaml") << "graph: g\n" << graph_hal
                                << "nodes:\n  - id: session\n    type: hal.Session\n"
                                   "    params: {protocol: wave.yaml, progress: false}\n"
                                   "    outputs: {proprio: proprio, report: report}\n";
  RunRequest req;
  req.graph_path = (dir / "g.yaml").string();
  req.output_dir = dir / "out";
  req.load.hal_binding = cli_binding;
  return run_graph_file(req);
}

TEST(HalSection, TheSessionNodeRunsOnTheChosenBinding) {
  const RunOutcome out = run_wave("hal: {binding: sim}\n", "wam:emulated");
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  EXPECT_EQ(out.results_json["provenance"]["hal"]["binding"], "wam:emulated");
  // Start-up, going home, the wave: seconds of simulated time on the emulated bus's clock.
  EXPECT_GT(out.results_json["provenance"]["sim_s"].get<double>(), 2.0);

  const RunOutcome bad = run_wave("hal: {binding: wam}\n", std::nullopt);
  ASSERT_FALSE(bad.ok());
  const std::string e = bad.status ? "" : bad.status.error().to_string();
  EXPECT_NE(e.find("hal binding 'wam': unknown (valid: sim, wam:emulated, wam:<CAN interface>"), std::string::npos) << e;
}

}  // namespace
}  // namespace grounded
