// Label-shuffle baseline for information gain (Griffith 2011, §5.3.3): the
// truth labels are permuted at random R times (which keeps both the class sizes
// and the cluster sizes), the information gain of the categorisation is
// recomputed against each permutation, and the mean and standard deviation are
// reported. The analytic limit of the mean is the expected mutual information
// (information.h). Deterministic for a given seed; values in bits.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace grounded::eval {

struct ShuffleBaselineOptions {
  int shuffles = 100;          // R, the thesis uses 100
  std::uint64_t seed = 0;      // std::mt19937_64 seed
};

struct ShuffleBaseline {
  double mean = 0.0;           // mean IG over the R shuffles, bits
  double sd = 0.0;             // sample standard deviation (divisor R - 1; 0 when R = 1)
  double p95 = 0.0;            // 95th percentile (linear interpolation, as numpy)
  double expected = 0.0;       // analytic E[IG] under permutation (Vinh et al. 2010), bits
  std::vector<double> values;  // the R shuffled IGs, in draw order
};

// Items with a negative label in either input are left out before shuffling.
// Throws std::invalid_argument when shuffles < 1 or the lengths differ.
ShuffleBaseline shuffle_baseline(std::span<const int> truth, std::span<const int> clusters,
                                 const ShuffleBaselineOptions& options = {});

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;  // sample s.d. (divisor n - 1); 0 for fewer than two values
};
MeanSd mean_sd(std::span<const double> values);

}  // namespace grounded::eval
