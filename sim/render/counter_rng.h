// Deterministic random numbers for the simulated sensors (camera and microphone noise).
//
// SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014):
// the output function is a strong 64-bit mixer, so mix64(seed ^ counter) works as a counter-based
// generator: any pixel of any frame draws its noise without advancing shared state, which keeps
// results independent of call order and of how work is split. Same inputs = same bits everywhere.
#pragma once

#include <cstdint>

namespace grounded::sim {

// The SplitMix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The base of one independent stream of a seed; hoist it out of per-pixel loops.
constexpr std::uint64_t stream_base(std::uint64_t seed, std::uint64_t stream) { return mix64(seed ^ mix64(stream)); }

// A key for one element of a stream: (seed, stream id, index) -> 64 bits.
constexpr std::uint64_t stream_key(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix64(stream_base(seed, stream) ^ index);
}

// Uniform double in [0, 1) from 64 random bits (the top 53).
constexpr double unit_double(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Approximately standard-normal value from 64 random bits: the sum of four 16-bit uniforms
// (Irwin-Hall, n = 4), centred and scaled to unit variance. Bounded to about +-3.46 sigma, which is
// what a sensor noise model wants (no rare huge outliers).
constexpr double approx_normal(std::uint64_t bits) {
  const double s = static_cast<double>(bits & 0xffff) + static_cast<double>((bits >> 16) & 0xffff) +
                   static_cast<double>((bits >> 32) & 0xffff) + static_cast<double>(bits >> 48);
  // mean 4 * 32767.5; variance 4 * (65536^2 - 1) / 12
  return (s - 131070.0) * (1.0 / 37837.23);
}

// A sequential SplitMix64 stream (for the audio noise sources, which run sample by sample).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1).
  double uniform_pm1() { return unit_double(next()) * 2.0 - 1.0; }

 private:
  std::uint64_t state_;
};

}  // namespace grounded::sim
