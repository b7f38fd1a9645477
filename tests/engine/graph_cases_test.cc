// Golden bad-graph cases: every tests/engine/cases/NN_name.yaml must fail to
// load, and each line of its NN_name.expected must appear, exactly, among the
// reported errors (paths shortened to the file name). A first-line comment
// "# set: k=v" passes --set k=v. GROUNDED_UPDATE_GOLDEN=1 rewrites the
// .expected files from the current messages (review the diff!).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/graph_runner.h"
#include "tests/engine/testing_nodes.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(GROUNDED_SOURCE_DIR) / "tests/engine/cases";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

std::string messages_for(const fs::path& file) {
  LoadOptions options;
  const std::string text = read(file);
  if (text.rfind("# set: ", 0) == 0) {
    const std::string kv = text.substr(7, text.find('\n') - 7);
    options.overrides.emplace_back(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
  }
  Diagnostics d;
  (void)load_and_validate(file.string(), options, d);
  std::string out = d.to_string();
  // Shorten the absolute path of the case (and of files next to it).
  const std::string dir = file.parent_path().string() + "/";
  for (size_t at; (at = out.find(dir)) != std::string::npos;) out.erase(at, dir.size());
  return out;
}

std::vector<fs::path> cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kCases))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class GraphCase : public ::testing::TestWithParam<fs::path> {};

TEST_P(GraphCase, ReportsTheExpectedErrors) {
  testing::link_testing_nodes();
  const fs::path yaml = GetParam();
  fs::path expected_file = yaml;
  expected_file.replace_extension(".expected");
  const std::string actual = messages_for(yaml);
  ASSERT_FALSE(actual.empty()) << yaml << " loaded without errors";
  if (std::getenv("GROUNDED_UPDATE_GOLDEN")) {
    std::ofstream(expected_file) << actual;
    GTEST_SKIP() << "rewrote " << expected_file;
  }
  ASSERT_TRUE(fs::exists(expected_file)) << "no " << expected_file << "; actual:\n" << actual;
  const auto got = lines(actual);
  for (const auto& want : lines(read(expected_file))) {
    EXPECT_NE(std::find(got.begin(), got.end(), want), got.end()) << "missing: " << want << "\nactual:\n" << actual;
  }
  // Every error names its place: a file position, or the command line.
  for (const auto& line : got)
    EXPECT_TRUE(line.find(".yaml:") != std::string::npos || line.rfind("command line", 0) == 0) << line;
}

INSTANTIATE_TEST_SUITE_P(Golden, GraphCase, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.stem().string(); });

TEST(GraphCases, AtLeastTwentyCases) { EXPECT_GE(cases().size(), 20u); }

}  // namespace
}  // namespace grounded
