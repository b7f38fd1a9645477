// Provenance (results.json `provenance.versions.git`): the binary names the git revision it was
// built from. The revision is taken at every build (cmake/GroundedGitDescribe.cmake); when it was
// taken at configure time, binaries built after later commits named an older one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/version.h"

namespace grounded {
namespace {

// `git describe --always --dirty --tags` gives HASH, TAG or TAG-N-gHASH, each maybe -dirty.
std::string revision_of(std::string describe) {
  const std::string dirty = "-dirty";
  if (describe.size() > dirty.size() && describe.ends_with(dirty)) describe.resize(describe.size() - dirty.size());
  const auto g = describe.rfind("-g");
  return g == std::string::npos ? describe : describe.substr(g + 2);
}

TEST(VersionInfo, NamesACommitOfTheCheckoutItWasBuiltFrom) {
  const std::filesystem::path source(GROUNDED_SOURCE_DIR);
  const std::string git = version_info().at("git").get<std::string>();
  if (!std::filesystem::exists(source / ".git")) {
    EXPECT_EQ(git, "unknown") << "built outside a git checkout";
    return;
  }
  ASSERT_NE(git, "unknown");
  ASSERT_EQ(git.find_first_of(" \t\n'\"\\;&|$`"), std::string::npos) << git;
  const std::string command =
      "git -C '" + source.string() + "' cat-file -e '" + revision_of(git) + "^{commit}' 2>/dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << "'" << git << "' names no commit of " << source;
}

}  // namespace
}  // namespace grounded
