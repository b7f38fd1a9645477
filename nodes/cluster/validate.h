// Input checks shared by the clustering algorithms: every failure throws
// std::invalid_argument with a message that names the input, row and column,
// so that the node adapters can pass it on to the user unchanged.
#pragma once

#include <Eigen/Core>
#include <string>

namespace grounded::cluster {

// Throws "<name>: NaN at row r, column c" (or "infinite value at ...").
void require_finite(const Eigen::MatrixXd& m, const std::string& name);

// Throws "<name>: value v at row r, column c is too large to cluster (|v| > 1e+150: ...)" where a
// finite value is so large that squared distances, sums of squares or a similarity matrix's
// degrees would overflow a double (to inf, and then NaN or a wrong cut value), which would
// otherwise come out as silently wrong clusters or figures.
void require_squarable(const Eigen::MatrixXd& m, const std::string& name);
inline constexpr double kLargestSquarable = 1e150;

// Throws "<name>: must be square, got R x C".
void require_square(const Eigen::MatrixXd& m, const std::string& name);

}  // namespace grounded::cluster
