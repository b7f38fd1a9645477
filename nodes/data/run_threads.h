// A ParallelFor (nodes/data/parallel_for.h) on the run's threads, for a node to hand to the
// algorithm it adapts: Context::parallel_for in chunks of one index.
#pragma once

#include "engine/node.h"
#include "nodes/data/parallel_for.h"

namespace grounded {

inline ParallelFor on_run_threads(const Context& ctx) {
  return [&ctx](std::size_t n, const std::function<void(std::size_t)>& body) {
    ctx.parallel_for(n, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) body(i);
    });
  };
}

}  // namespace grounded
