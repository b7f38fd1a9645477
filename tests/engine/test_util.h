// Helpers for engine tests: write a graph to a temp folder, run it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/graph_runner.h"
#include "tests/engine/testing_nodes.h"

namespace grounded::testing {

inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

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
