// What built this binary: the grounded version, the git revision of the
// checkout it was built from, compiler and library versions (provenance).
#pragma once

#include <nlohmann/json.hpp>

namespace grounded {
nlohmann::json version_info();
}
