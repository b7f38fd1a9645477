// How an algorithm library is handed parallelism without depending on the engine: a ParallelFor
// runs body(0) ... body(n - 1), in any order and on any threads. Nodes pass the engine's threads
// (nodes/data/run_threads.h); serial_for runs them one after another in the caller. An algorithm
// that takes one must give the same result whatever order the bodies run in.
#pragma once

#include <cstddef>
#include <functional>

namespace grounded {

using ParallelFor = std::function<void(std::size_t n, const std::function<void(std::size_t)>& body)>;

inline void serial_for(std::size_t n, const std::function<void(std::size_t)>& body) {
  for (std::size_t i = 0; i < n; ++i) body(i);
}

}  // namespace grounded
