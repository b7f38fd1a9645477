#include "nodes/cluster/validate.h"

#include <stdexcept>

namespace grounded::cluster {

void require_square(const Eigen::MatrixXd& m, const std::string& name) {
  if (m.rows() != m.cols()) {
    throw std::invalid_argument(name + ": must be square, got " + std::to_string(m.rows()) + " x " +
                                std::to_string(m.cols()));
  }
}

}  // namespace grounded::cluster
