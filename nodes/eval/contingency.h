// Contingency table of two labellings of the same items: the shared input of
// every evaluation measure in this family (entropy, information gain, NMI,
// ARI, purity).
//
// Convention a caller may rely on: labels are arbitrary ints; a NEGATIVE label
// means "missing" and the item is left out of the table (an item is counted
// only when both labellings label it). Distinct label values are mapped to
// rows/columns in increasing value order, so the table is deterministic.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace grounded::eval {

struct Contingency {
  Eigen::MatrixXd counts;    // counts(i, j) = items with a == row_labels[i] and b == col_labels[j]
  std::vector<int> row_labels;  // distinct values of a (ascending)
  std::vector<int> col_labels;  // distinct values of b (ascending)
  std::vector<int> items;       // indices of the items counted (both labelled)
  double total = 0.0;           // number of items counted
};

// Throws std::invalid_argument naming `a_name`/`b_name` when the lengths differ.
Contingency contingency(std::span<const int> a, std::span<const int> b,
                        const char* a_name = "a", const char* b_name = "b");

// Maps labels to 0..k-1 in order of first appearance; negative labels stay -1.
// Returns k. Used to make labellings comparable and outputs canonical.
int relabel_by_first_appearance(std::vector<int>& labels);

}  // namespace grounded::eval
