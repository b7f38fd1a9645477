// k-nearest-neighbour classification (Cover & Hart 1967), as used in
// Griffith 2011 §5.5 (k = 3, Euclidean) and, with k = 1, §4.2.6.
//
// Deterministic tie-breaking: neighbours are ordered by squared Euclidean
// distance, equal distances by training row (lower first); the majority label
// among the k nearest wins. Equal votes go (KnnTies) to the smallest label, as
// scipy's mode in sklearn's KNeighborsClassifier does (sklearn's order among
// equal distances is not specified, so results agree with it when distances
// differ), or to the tied label whose nearest neighbour is nearest (MATLAB
// fitcknn's BreakTies 'nearest'). The second is the one to use when labels
// are names without an order, such as the categories a clustering numbered:
// with three neighbours in three categories the smallest number would win
// whichever is nearest.
// Layout: rows are samples. Pure functions; safe to call from many threads.
#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace grounded::learn {

// Indices of the k nearest training rows to `query`, nearest first.
// Throws std::invalid_argument when k is outside 1..rows or sizes differ.
std::vector<int> nearest_neighbors(const Eigen::MatrixXd& train, const Eigen::Ref<const Eigen::RowVectorXd>& query,
                                   int k);

enum class KnnTies { smallest_label, nearest };

// Predicted label per query row. labels has one entry per training row.
// Throws std::invalid_argument on mismatched sizes, k outside 1..rows, or
// non-finite values or values beyond +-1e150 (naming row and column: numeric/matrix_checks.h).
std::vector<int> knn_predict(const Eigen::MatrixXd& train, std::span<const int> labels, const Eigen::MatrixXd& queries,
                             int k = 3, KnnTies ties = KnnTies::smallest_label);

}  // namespace grounded::learn
