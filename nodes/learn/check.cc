#include "nodes/learn/check.h"

#include <cmath>
#include <stdexcept>

namespace grounded::learn {

void check_finite(const Eigen::MatrixXd& m, const std::string& what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(m(r, c)))
        throw std::invalid_argument(what + ": non-finite value at row " + std::to_string(r) + ", column " +
                                    std::to_string(c));
}

}  // namespace grounded::learn
