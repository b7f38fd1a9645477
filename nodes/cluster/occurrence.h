// Interaction histories: per object, how often each outcome class occurred.
// Griffith (2011) z-normalises these counts per class across objects before
// X-means in chapter 4 (H_i), and uses them as a probability distribution,
// E_u = count / number of interactions (count / 100 there), in chapter 5.
// Pure functions; thread-safe.
#pragma once

#include <Eigen/Core>
#include <span>

namespace grounded::cluster {

enum class OccurrenceNorm {
  counts,       // raw counts
  probability,  // each row divided by that object's number of counted interactions
};

// object_of[i], outcome_of[i]: object id and outcome class of interaction i.
// A negative outcome (no class, e.g. a failed trial) is skipped. n_objects and
// n_classes < 0 mean "max id + 1". Returns n_objects x n_classes; an object
// with no counted interaction gets a row of zeros in both modes.
// Throws std::invalid_argument naming the interaction whose object id is
// negative or out of range, or mismatched lengths.
Eigen::MatrixXd occurrence(std::span<const int> object_of, std::span<const int> outcome_of,
                           int n_objects = -1, int n_classes = -1,
                           OccurrenceNorm norm = OccurrenceNorm::probability);

// Column-wise z-score: (x - mean) / sd with sd of divisor (rows - ddof); a
// column with sd = 0 becomes all zeros (it carries no information).
// ddof = 1 is MATLAB's zscore, ddof = 0 numpy's default. Throws for NaN/inf
// ("matrix: NaN at row r, column c"), a value beyond +-1e150 (numeric/matrix_checks.h) or ddof
// outside {0, 1}.
Eigen::MatrixXd zscore_columns(const Eigen::MatrixXd& m, int ddof = 1);

}  // namespace grounded::cluster
