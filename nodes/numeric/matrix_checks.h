// Input checks shared by the algorithm libraries that compute with the numbers of a matrix
// (clustering, PCA, k-NN, sparse coding, SOMs). Every failure throws std::invalid_argument with
// a message that names the input, row and column, so that node adapters can pass it on unchanged.
#pragma once

#include <Eigen/Core>
#include <string>

namespace grounded::numeric {

// The largest magnitude an entry may have: its square (1e300) and sums of up to ~1e8 such squares
// stay finite. Beyond it squared distances, covariances and similarity degrees overflow to inf,
// and then come out as NaN or as a wrong figure rather than as an error.
inline constexpr double kLargestUsable = 1e150;

// Throws for the first bad entry in row order:
//   "<name>: NaN at row r, column c"
//   "<name>: infinite value at row r, column c"
//   "<name>: value v at row r, column c is too large (|v| > 1e+150: squares and sums would
//    overflow); rescale the data"
// One vectorised pass when every entry is fine (the experience study checks 2000 x 2000
// similarity matrices thousands of times). An empty matrix passes.
void require_usable(const Eigen::MatrixXd& m, const std::string& name);

}  // namespace grounded::numeric
