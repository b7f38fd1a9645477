// Shape checks shared by the clustering algorithms (the numeric checks of every algorithm library
// are nodes/numeric/matrix_checks.h): a failure throws std::invalid_argument with a message that
// names the input, so that the node adapters can pass it on to the user unchanged.
#pragma once

#include <Eigen/Core>
#include <string>

namespace grounded::cluster {

// Throws "<name>: must be square, got R x C".
void require_square(const Eigen::MatrixXd& m, const std::string& name);

}  // namespace grounded::cluster
