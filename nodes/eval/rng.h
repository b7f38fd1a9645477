// Portable random draws for the clustering and evaluation algorithms.
//
// std::uniform_*_distribution are implementation-defined, so the same seed
// could give other numbers with another standard library. These draws use only
// std::mt19937_64's output (which the standard fixes) so that "same inputs +
// seed = bit-identical outputs" holds on every toolchain. Not thread-safe: give
// each thread its own engine.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <utility>

namespace grounded::eval {

using Rng = std::mt19937_64;

// Uniform double in [0, 1) with 53 random bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform integer in [0, n), n > 0, without modulo bias (rejection sampling).
inline std::uint64_t uniform_below(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

// Fisher-Yates shuffle driven by uniform_below.
template <typename T>
void shuffle(std::span<T> v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    std::swap(v[i - 1], v[uniform_below(rng, i)]);
  }
}

}  // namespace grounded::eval
