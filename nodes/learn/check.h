// Input checks shared by the learn algorithms (messages name row and column).
#pragma once

#include <Eigen/Core>

#include <string>

namespace grounded::learn {

// Throws std::invalid_argument "<what>: non-finite value at row r, column c".
void check_finite(const Eigen::MatrixXd& m, const std::string& what);

}  // namespace grounded::learn
