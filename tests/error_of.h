// The message a call throws, for tests that check an error's text word for word: one helper
// instead of a try / FAIL / catch block in every test.
#pragma once

#include <exception>
#include <string>

namespace grounded::testing {

// What `f` throws as an E (by default any std::exception), "(no error)" if it returns. An
// exception of another type is not caught, so the test fails on it.
template <typename E = std::exception, typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace grounded::testing
