// Where a HAL test writes the files it loads back (protocols, mostly): under the build tree, in a
// folder of the running test's own. ctest runs every test as a process of its own, in parallel,
// and two tests that write one path can read each other's half-written text.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace grounded::hal {

inline std::filesystem::path test_file(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  // Parameterised tests' names hold '/', which would nest folders; that is harmless.
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "tests" / "hal" / "files" /
                   (std::string(test->test_suite_name()) + "." + test->name());
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace grounded::hal
