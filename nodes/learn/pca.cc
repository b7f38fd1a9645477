// PCA as in scikit-learn 1.2 (sklearn/decomposition/_pca.py, _fit_full and
// utils.extmath.svd_flip); see pca.h for the conventions kept.
#include "nodes/learn/pca.h"

#include "nodes/numeric/matrix_checks.h"

#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::learn {

PcaModel fit_pca(const Eigen::MatrixXd& samples, const PcaOptions& options) {
  const Eigen::Index n = samples.rows(), d = samples.cols();
  if (n < 2) throw std::invalid_argument("pca: need at least 2 samples (rows), got " + std::to_string(n));
  if (d < 1) throw std::invalid_argument("pca: samples have no features (columns)");
  numeric::require_usable(samples, "pca");
  const Eigen::Index rank_max = std::min(n, d);
  if (options.components < 0 || options.components > rank_max)
    throw std::invalid_argument("pca: components must be in 0.." + std::to_string(rank_max) + ", got " +
                                std::to_string(options.components));
  if (options.components == 0 && (options.variance_fraction < 0 || options.variance_fraction >= 1 ||
                                  !std::isfinite(options.variance_fraction)))
    throw std::invalid_argument("pca: variance_fraction must be in (0, 1), got " +
                                std::to_string(options.variance_fraction));

  PcaModel model;
  model.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - model.mean.transpose();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::MatrixXd u = svd.matrixU(), v = svd.matrixV();
  const Eigen::VectorXd s = svd.singularValues();
  for (Eigen::Index j = 0; j < u.cols(); ++j) {
    Eigen::Index at;
    u.col(j).cwiseAbs().maxCoeff(&at);
    if (u(at, j) < 0) {
      u.col(j) = -u.col(j);
      v.col(j) = -v.col(j);
    }
  }
  const Eigen::VectorXd variance = s.array().square() / double(n - 1);
  const double total = variance.sum();
  const Eigen::VectorXd ratio = total > 0 ? Eigen::VectorXd(variance / total) : Eigen::VectorXd::Zero(variance.size());

  Eigen::Index k = rank_max;
  if (options.components > 0) {
    k = options.components;
  } else if (options.variance_fraction > 0) {
    double cumulative = 0;
    Eigen::Index at_or_below = 0;  // number of cumulative ratios <= fraction
    for (Eigen::Index i = 0; i < ratio.size(); ++i) {
      cumulative += ratio(i);
      if (cumulative <= options.variance_fraction) at_or_below = i + 1;
    }
    k = std::min(at_or_below + 1, rank_max);
  }
  model.components = v.leftCols(k);
  model.singular_values = s.head(k);
  model.explained_variance = variance.head(k);
  model.explained_variance_ratio = ratio.head(k);
  return model;
}

Eigen::MatrixXd pca_transform(const PcaModel& model, const Eigen::MatrixXd& samples) {
  if (samples.cols() != model.mean.size())
    throw std::invalid_argument("pca_transform: samples have " + std::to_string(samples.cols()) +
                                " features, the model " + std::to_string(model.mean.size()));
  numeric::require_usable(samples, "pca_transform");
  return (samples.rowwise() - model.mean.transpose()) * model.components;
}

}  // namespace grounded::learn
