// Small node types for engine tests and benchmarks (registered under test.*
// and eval.Test*); they exercise the scheduler without any algorithm.
#pragma once

#include <cstdint>

namespace grounded::testing {
// Call from a test to make sure this file's registrations are linked in.
void link_testing_nodes();
}
