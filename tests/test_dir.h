// Folders under the build tree for the files tests write and load back (protocols, graphs, run
// outputs). test_dir() is the running test case's own: ctest runs every case as a process of its
// own, two or more at a time, and two cases that write one path read each other's half-written
// or different text (on a fresh machine Protocol.ErrorsNameTheLineAndTheField and
// Protocol.DropSquareWidthForTheUniformKinds failed that way, both writing one bad.yaml).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace grounded::testing {

// <build>/test-tmp/<name>, emptied and created: for a test that names its own folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// <build>/test-tmp/cases/<suite>.<case>, created, with what an earlier run left in it. The names
// of parameterised cases hold '/', which nests a folder; that is harmless.
inline std::filesystem::path test_dir() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / "cases" /
                   (std::string(test->test_suite_name()) + "." + test->name());
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace grounded::testing
