// Pair-counting and majority-vote agreement between a categorisation and truth
// labels: adjusted Rand index (Hubert & Arabie 1985), purity, and the objects a
// categorisation gets wrong when each cluster is named by its majority truth
// label (how Griffith 2011 counts "1 of 20 wrong").
// Labels: negative = missing, left out pairwise (see contingency.h).
#pragma once

#include <span>
#include <vector>

namespace grounded::eval {

// ARI in [-1, 1]; 1 for identical partitions. As scikit-learn, 1.0 when both
// partitions are trivial in the same way (no pairs to disagree on).
double adjusted_rand_index(std::span<const int> truth, std::span<const int> clusters);

// Fraction of counted items whose truth label is their cluster's majority label.
double purity(std::span<const int> truth, std::span<const int> clusters);

struct Misclassified {
  std::vector<int> items;           // indices of items whose truth label != their cluster's majority
  std::vector<int> cluster_labels;  // distinct cluster labels (ascending)
  std::vector<int> majority;        // majority truth label of each entry of cluster_labels;
                                    // a tie goes to the smallest truth label
};
Misclassified misclassified(std::span<const int> truth, std::span<const int> clusters);

// Whether a and b split the items that both label in the same way, whatever
// their clusters are called: every cluster of one meets exactly one cluster
// of the other. How the thesis's "matched the unified categorisation" is
// counted (§5.4.2, §5.6). Throws std::invalid_argument when the lengths differ.
bool same_partition(std::span<const int> a, std::span<const int> b);

}  // namespace grounded::eval
