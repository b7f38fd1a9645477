// Runs a YAML graph written by a node test, with its small data files, in a
// fresh folder under the build tree (shared by the cluster and eval node tests).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "engine/graph_runner.h"

namespace grounded::testing {

inline RunOutcome run_graph(const std::string& name, const std::string& yaml,
                            const std::map<std::string, std::string>& files = {}) {
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / "nodes" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  std::ofstream(dir / "graph.yaml") << yaml;
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / "out";
  return run_graph_file(req);
}

// The whole failure text of a run: validation diagnostics or the run's error.
inline std::string failure_text(const RunOutcome& out) {
  if (!out.diagnostics.ok()) return out.diagnostics.to_string();
  return out.status ? std::string() : out.status.error().message();
}

inline const nlohmann::json& results(const RunOutcome& out) { return out.results_json["results"]; }

// Wires io.ReadTruth's TruthLabels into `input` of `node_type` and expects
// validation to refuse it (only eval.* nodes may read ground truth).
inline void expect_truth_refused(const std::string& name, const std::string& node_type, const std::string& input) {
  const auto out = run_graph(name,
                             "graph: cheat\nnodes:\n"
                             "  - {id: truth, type: io.ReadTruth, params: {path: truth.csv}, outputs: {truth: truth}}\n"
                             "  - {id: learner, type: " +
                                 node_type + ", inputs: {" + input + ": truth}}\n",
                             {{"truth.csv", "item,class\na,x\n"}});
  ASSERT_FALSE(out.diagnostics.ok()) << node_type << " accepted ground truth";
  EXPECT_NE(out.diagnostics.to_string().find("only evaluation nodes (eval.*) may see ground truth"),
            std::string::npos)
      << out.diagnostics.to_string();
}

}  // namespace grounded::testing
