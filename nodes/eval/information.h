// Information-theoretic measures of a categorisation against truth labels.
//
// Griffith (2011) §5.3 scores a categorisation C of the objects O against the
// human labels by its information gain
//     IG = H(O) - sum_i |O_i|/|O| * H(O_i),   logs base 2 (bits),
// where O_i are the objects in cluster i and H is the entropy of the truth
// labels. IG equals the mutual information I(Y;C). Strehl & Ghosh (2002) use
// NMI = I / sqrt(H(Y) H(C)) (geometric); scikit-learn >= 0.22 defaults to the
// arithmetic mean, so both are offered. The expected MI under random
// permutations is Vinh, Epps & Bailey (2010), eq. 24a.
//
// Everything here returns BITS (log2), also where scikit-learn returns nats.
// Labels: negative = missing, left out pairwise (see contingency.h).
// Pure functions; thread-safe.
#pragma once

#include <span>

#include "nodes/eval/contingency.h"

namespace grounded::eval {

// H of the label distribution (items with negative labels are ignored), bits.
double entropy(std::span<const int> labels);
// H of a distribution given by non-negative counts, bits; 0 for an empty one.
double entropy_of_counts(std::span<const double> counts);

// I(a; b) in bits over the items both label.
double mutual_information(std::span<const int> a, std::span<const int> b);
double mutual_information(const Contingency& c);

// The thesis's formula; equals mutual_information(truth, clusters).
double information_gain(std::span<const int> truth, std::span<const int> clusters);

enum class NmiNormalization { geometric, arithmetic, min, max };

// NMI = I / norm(H(a), H(b)). Convention (as scikit-learn): 1 when both
// labellings put every counted item in one cluster (or count no item),
// otherwise 0 when I = 0.
double nmi(std::span<const int> a, std::span<const int> b,
           NmiNormalization norm = NmiNormalization::geometric);
double nmi(const Contingency& c, NmiNormalization norm = NmiNormalization::geometric);

// Analytic expectation of I(a; b) in bits over all permutations of the items
// with both marginals fixed (Vinh et al. 2010). The limit of the shuffle baseline.
double expected_mutual_information(std::span<const int> a, std::span<const int> b);
double expected_mutual_information(const Contingency& c);

}  // namespace grounded::eval
