// Helpers for engine tests: write a graph to a temp folder, run it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/graph_runner.h"
#include "tests/engine/testing_nodes.h"
#include "tests/test_dir.h"  // temp_dir, test_dir

namespace grounded::testing {

inline std::string write_graph(const std::filesystem::path& dir, const std::string& text,
                               const std::string& name = "graph.yaml") {
  link_testing_nodes();
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace grounded::testing
