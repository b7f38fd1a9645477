#include "nodes/numeric/matrix_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grounded::numeric {

void require_usable(const Eigen::MatrixXd& m, const std::string& name) {
  // NaN fails the comparison too, so this one test passes exactly the usable matrices.
  if ((m.array().abs() <= kLargestUsable).all()) return;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const double v = m(r, c);
      if (std::abs(v) <= kLargestUsable) continue;
      const std::string at = " at row " + std::to_string(r) + ", column " + std::to_string(c);
      if (std::isnan(v)) throw std::invalid_argument(name + ": NaN" + at);
      if (std::isinf(v)) throw std::invalid_argument(name + ": infinite value" + at);
      std::ostringstream s;
      s << name << ": value " << v << at << " is too large (|v| > " << kLargestUsable
        << ": squares and sums would overflow); rescale the data";
      throw std::invalid_argument(s.str());
    }
  }
}

}  // namespace grounded::numeric
