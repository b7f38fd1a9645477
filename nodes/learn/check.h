// Input checks shared by the learn algorithms (messages name row and column).
#pragma once

#include <Eigen/Core>

#include <string>

namespace grounded::learn {

// Throws std::invalid_argument "<what>: non-finite value at row r, column c", or "<what>: value v
// at row r, column c is too large (|v| > 1e+150: ...)" for a finite value so large that the
// squares and sums of squares every learn algorithm forms (covariances, distances, codes) would
// overflow a double and come out as NaN rather than as an error.
void check_values(const Eigen::MatrixXd& m, const std::string& what);
inline constexpr double kLargestSquarable = 1e150;

}  // namespace grounded::learn
