#include "nodes/learn/check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grounded::learn {

void check_values(const Eigen::MatrixXd& m, const std::string& what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const double v = m(r, c);
      if (!std::isfinite(v)) {
        throw std::invalid_argument(what + ": non-finite value at row " + std::to_string(r) + ", column " +
                                    std::to_string(c));
      }
      if (std::abs(v) > kLargestSquarable) {
        std::ostringstream s;
        s << what << ": value " << v << " at row " << r << ", column " << c << " is too large (|v| > "
          << kLargestSquarable << ": its squares would overflow); rescale the data";
        throw std::invalid_argument(s.str());
      }
    }
  }
}

}  // namespace grounded::learn
