// Resampling for Griffith (2011) §5.6: the experience curve (how much
// interaction a robot needs: for N = 10..100 draw N of each object's
// interactions at random, rerun the learning, R = 100 repeats, report mean and
// s.d.) and order dependence (rerun on R shuffled orders of the data).
// Determinism: every draw comes from std::mt19937_64 seeded from `seed` (and N,
// so that one N's subsamples do not depend on which other N were asked for).
// Thread-safe; `score` may run in any thread the caller likes, but is called
// here in a fixed order.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace grounded::cluster {

// R subsamples; each holds, for every object, `per_object` of its
// interactions drawn uniformly without replacement, as ascending interaction
// indices. object_of[i] = object of interaction i. Throws
// std::invalid_argument naming the object that has fewer than per_object
// interactions, or per_object < 1, repeats < 1, a negative object id.
std::vector<std::vector<int>> experience_subsamples(std::span<const int> object_of, int per_object,
                                                    int repeats, std::uint64_t seed);

// R uniformly random permutations of 0..n-1.
std::vector<std::vector<int>> shuffled_orders(int n, int repeats, std::uint64_t seed);

struct CurvePoint {
  int per_object = 0;          // N
  double mean = 0.0;           // mean score over the R subsamples
  double sd = 0.0;             // sample s.d. (divisor R - 1)
  std::vector<double> scores;  // the R scores, in draw order
};

// For each N in `per_object`, scores each of R subsamples (score receives the
// interaction indices) and summarises: the experience-curve table.
std::vector<CurvePoint> experience_curve(std::span<const int> object_of, std::span<const int> per_object,
                                         int repeats, std::uint64_t seed,
                                         const std::function<double(const std::vector<int>&)>& score);

}  // namespace grounded::cluster
