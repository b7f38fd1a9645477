#include "engine/version.h"

#include <zlib.h>

#include "grounded_git.h"  // GROUNDED_GIT, written at every build (cmake/GroundedGitDescribe.cmake)

#ifndef GROUNDED_VERSION
#define GROUNDED_VERSION "unknown"
#endif

namespace grounded {

nlohmann::json version_info() {
  return {{"grounded", GROUNDED_VERSION},
          {"git", GROUNDED_GIT},
          {"compiler", __VERSION__},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                                "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
          {"zlib", ZLIB_VERSION}};
}

}  // namespace grounded
