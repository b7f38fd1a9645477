#include "nodes/cluster/validate.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grounded::cluster {

void require_finite(const Eigen::MatrixXd& m, const std::string& name) {
  if (m.allFinite()) return;  // the common case, in storage order; the loop below finds the first bad entry by row
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const double v = m(r, c);
      if (std::isfinite(v)) continue;
      throw std::invalid_argument(name + ": " + (std::isnan(v) ? "NaN" : "infinite value") +
                                  " at row " + std::to_string(r) + ", column " + std::to_string(c));
    }
  }
}

void require_squarable(const Eigen::MatrixXd& m, const std::string& name) {
  if (m.size() == 0 || m.cwiseAbs().maxCoeff() <= kLargestSquarable) return;  // (maxCoeff needs an entry)
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (std::abs(m(r, c)) <= kLargestSquarable) continue;
      std::ostringstream s;
      s << name << ": value " << m(r, c) << " at row " << r << ", column " << c << " is too large to cluster (|v| > "
        << kLargestSquarable << ": squares and sums would overflow); rescale the data";
      throw std::invalid_argument(s.str());
    }
  }
}

void require_square(const Eigen::MatrixXd& m, const std::string& name) {
  if (m.rows() != m.cols()) {
    throw std::invalid_argument(name + ": must be square, got " + std::to_string(m.rows()) + " x " +
                                std::to_string(m.cols()));
  }
}

}  // namespace grounded::cluster
