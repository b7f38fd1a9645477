#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_runner.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_graphs() {
  std::vector<fs::path> out;
  for (const char* dir : {"graphs", "graphs/examples"}) {
    const fs::path d = fs::path(GROUNDED_SOURCE_DIR) / dir;
    if (!fs::exists(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.path().extension() != ".yaml") continue;
      // Object sets and materials live beside the graphs; a graph has `graph:`.
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      if (text.rfind("graph:", 0) == 0 || text.find("\ngraph:") != std::string::npos) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedGraph : public ::testing::TestWithParam<fs::path> {};

// Guards against node registrations lost at link time and against graphs
// that rot when a node's contract changes.
TEST_P(ShippedGraph, Validates) {
  Diagnostics d;
  const ValidatedGraph g = load_and_validate(GetParam().string(), {}, d);
  EXPECT_TRUE(d.ok()) << d.to_string();
  EXPECT_FALSE(g.nodes.empty());
}

INSTANTIATE_TEST_SUITE_P(Graphs, ShippedGraph, ::testing::ValuesIn(shipped_graphs()), [](const auto& info) {
  std::string name = info.param.parent_path().filename().string() + "_" + info.param.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

// Issue 7: each chapter graph takes `--set seed=S` (the run's seed, as `--seed S`), and those
// that simulate take `--set trials=N`.
TEST(ChapterGraphs, TakeSetSeedAndSetTrials) {
  for (const char* name : {"ch4_push", "ch5_multimodal", "ch5_robustness", "ch5_experience", "ch6_dependency"}) {
    SCOPED_TRACE(name);
    LoadOptions o;
    o.overrides = {{"seed", "5"}};
    const std::string graph(name);
    if (graph != "ch5_robustness" && graph != "ch5_experience") o.overrides.emplace_back("trials", "3");
    Diagnostics d;
    const ValidatedGraph g = load_and_validate((fs::path(GROUNDED_SOURCE_DIR) / "graphs" / (graph + ".yaml")).string(), o, d);
    ASSERT_TRUE(d.ok()) << d.to_string();
    EXPECT_EQ(g.spec.seed, 5u);
    if (o.overrides.size() == 2) EXPECT_EQ(g.spec.params.at("trials"), 3);
  }
}

TEST(Quickstart, FindsTheThreeBlobs) {
  RunRequest req;
  req.graph_path = (fs::path(GROUNDED_SOURCE_DIR) / "graphs/quickstart.yaml").string();
  req.output_dir = fs::path(GROUNDED_BINARY_DIR) / "test-tmp/quickstart";
  const RunOutcome out = run_graph_file(req);
  ASSERT_TRUE(out.ok()) << out.diagnostics.to_string() << (out.status ? "" : out.status.error().to_string());
  EXPECT_EQ(out.results_json["results"]["xmeans"]["k"], 3);
  // The blobs were generated round robin: items 0, 3, 6, ... share a blob.
  const auto& labels = out.results_json["results"]["labels"]["labels"];
  ASSERT_EQ(labels.size(), 150u);
  for (size_t i = 3; i < 150; ++i) EXPECT_EQ(labels[i], labels[i % 3]) << "item " << i;
  EXPECT_NE(labels[0], labels[1]);
  EXPECT_NE(labels[1], labels[2]);
  EXPECT_NE(labels[0], labels[2]);
  EXPECT_TRUE(fs::exists(out.output_dir / "labels.csv"));
}

}  // namespace
}  // namespace grounded
