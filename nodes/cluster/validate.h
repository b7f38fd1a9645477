// Input checks shared by the clustering algorithms: every failure throws
// std::invalid_argument with a message that names the input, row and column,
// so that the node adapters can pass it on to the user unchanged.
#pragma once

#include <Eigen/Core>
#include <string>

namespace grounded::cluster {

// Throws "<name>: NaN at row r, column c" (or "infinite value at ...").
void require_finite(const Eigen::MatrixXd& m, const std::string& name);

// Throws "<name>: must be square, got R x C".
void require_square(const Eigen::MatrixXd& m, const std::string& name);

}  // namespace grounded::cluster
