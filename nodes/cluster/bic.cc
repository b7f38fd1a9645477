#include "nodes/cluster/bic.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace grounded::cluster {

BicVariant parse_bic_variant(const std::string& name) {
  if (name == "pelleg_moore") return BicVariant::pelleg_moore;
  if (name == "pyclustering") return BicVariant::pyclustering;
  throw std::invalid_argument("bic: unknown variant '" + name +
                              "' (expected 'pelleg_moore' or 'pyclustering')");
}

double bic(const Eigen::MatrixXd& X, std::span<const int> labels, const Eigen::MatrixXd& centers,
           BicVariant variant) {
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Index K = centers.cols();
  const double M = static_cast<double>(X.rows());
  const double R = static_cast<double>(X.cols());
  std::vector<double> size(static_cast<std::size_t>(K), 0.0);
  double sse = 0.0;
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    size[labels[i]] += 1.0;
    sse += (X.col(i) - centers.col(labels[i])).squaredNorm();
  }
  const double k = static_cast<double>(K);
  const double p = (k - 1.0) + M * k + 1.0;
  const double log2pi = std::log(2.0 * std::numbers::pi);

  if (variant == BicVariant::pyclustering) {
    if (R - k <= 0.0) return inf;
    const double sigma2 = sse / (R - k);
    if (sigma2 <= 0.0) return inf;
    double total = 0.0;
    for (double n : size) {
      const double l = n * std::log(n) - n * std::log(R) - n * 0.5 * log2pi -
                       n * M * 0.5 * std::log(sigma2) - (n - k) * 0.5;
      total += l - p * 0.5 * std::log(R);
    }
    return total;
  }

  if (R - k <= 0.0) return -inf;
  const double sigma2 = sse / (M * (R - k));
  if (sigma2 <= 0.0) return inf;
  double mixing = 0.0;
  for (double n : size) mixing += n * std::log(n / R);
  return mixing - R * M * 0.5 * (log2pi + std::log(sigma2)) - M * (R - k) * 0.5 -
         p * 0.5 * std::log(R);
}

}  // namespace grounded::cluster
