#include "nodes/cluster/xmeans.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "nodes/cluster/kmeans.h"
#include "nodes/numeric/matrix_checks.h"

namespace grounded::cluster {
namespace {

void check(const Eigen::MatrixXd& points, const XMeansOptions& o) {
  if (points.rows() == 0 || points.cols() == 0) {
    throw std::invalid_argument("points: empty matrix (" + std::to_string(points.rows()) + " x " +
                                std::to_string(points.cols()) + ")");
  }
  numeric::require_usable(points, "points");
  if (o.k_min < 1) throw std::invalid_argument("k_min: must be >= 1, got " + std::to_string(o.k_min));
  if (o.k_max < o.k_min) {
    throw std::invalid_argument("k_max: must be >= k_min (" + std::to_string(o.k_min) + "), got " +
                                std::to_string(o.k_max));
  }
  if (o.split_tries < 1) throw std::invalid_argument("split_tries: must be >= 1, got " + std::to_string(o.split_tries));
  if (o.initial_centers) {
    if (o.initial_centers->cols() != points.cols() || o.initial_centers->rows() < 1) {
      throw std::invalid_argument("initial_centers: need at least one row of " +
                                  std::to_string(points.cols()) + " columns, got " +
                                  std::to_string(o.initial_centers->rows()) + " x " +
                                  std::to_string(o.initial_centers->cols()));
    }
    numeric::require_usable(*o.initial_centers, "initial_centers");
  }
}

// Columns of X whose label is j.
Eigen::MatrixXd region(const Eigen::MatrixXd& X, const std::vector<int>& labels, int j, int size) {
  Eigen::MatrixXd out(X.rows(), size);
  Eigen::Index c = 0;
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    if (labels[i] == j) out.col(c++) = X.col(i);
  }
  return out;
}

// One improve-structure pass; returns the new centres (d x k').
Eigen::MatrixXd improve_structure(const Eigen::MatrixXd& X, const KMeansResult& model,
                                  const XMeansOptions& o, const KMeansOptions& ko, Rng& rng) {
  const Eigen::Index k = model.centers.cols();
  std::vector<int> sizes(static_cast<std::size_t>(k), 0);
  for (int l : model.labels) ++sizes[l];
  int free_centres = o.k_max - static_cast<int>(k);
  std::vector<Eigen::VectorXd> out;
  for (Eigen::Index j = 0; j < k; ++j) {
    bool split = false;
    if (sizes[j] >= 2 && free_centres > 0) {
      const Eigen::MatrixXd Xr = region(X, model.labels, static_cast<int>(j), sizes[j]);
      std::optional<KMeansResult> children;
      double child = 0.0;
      for (int t = 0; t < o.split_tries; ++t) {  // the best of the tries (ties: the earlier)
        KMeansResult c = kmeans_columns(Xr, kmeans_plus_plus(Xr, 2, rng, o.candidates), ko);
        if (c.centers.cols() != 2) continue;
        const double b = bic(Xr, c.labels, c.centers, o.bic);
        if (!children || b > child) {
          children = std::move(c);
          child = b;
        }
      }
      if (children) {
        const std::vector<int> zeros(static_cast<std::size_t>(sizes[j]), 0);
        const double parent = bic(Xr, zeros, model.centers.col(j), o.bic);
        if (parent < child) {
          out.emplace_back(children->centers.col(0));
          out.emplace_back(children->centers.col(1));
          --free_centres;
          split = true;
        }
      }
    }
    if (!split) out.emplace_back(model.centers.col(j));
  }
  Eigen::MatrixXd C(X.rows(), static_cast<Eigen::Index>(out.size()));
  for (std::size_t j = 0; j < out.size(); ++j) C.col(static_cast<Eigen::Index>(j)) = out[j];
  return C;
}

}  // namespace

XMeansResult xmeans(const Eigen::MatrixXd& points, const XMeansOptions& o) {
  check(points, o);
  const Eigen::MatrixXd X = points.transpose();
  Rng rng(o.seed);
  const KMeansOptions ko{.max_iterations = o.max_iterations, .tolerance = o.tolerance};
  Eigen::MatrixXd centers = o.initial_centers ? Eigen::MatrixXd(o.initial_centers->transpose())
                                              : kmeans_plus_plus(X, o.k_min, rng, o.candidates);
  if (centers.cols() > o.k_max) centers = centers.leftCols(o.k_max).eval();

  KMeansResult best;
  double best_bic = 0.0;
  int rounds = 0;
  for (;;) {
    KMeansResult model = kmeans_columns(X, centers, ko);
    ++rounds;
    const double model_bic = bic(X, model.labels, model.centers, o.bic);
    const bool keep_last = o.bic == BicVariant::pyclustering;
    if (rounds == 1 || keep_last || model_bic > best_bic) {
      best = model;
      best_bic = model_bic;
    }
    if (model.centers.cols() >= o.k_max) break;
    Eigen::MatrixXd next = improve_structure(X, model, o, ko, rng);
    if (next.cols() == model.centers.cols()) break;
    centers = std::move(next);
  }

  XMeansResult r;
  r.labels = std::move(best.labels);
  r.centers = best.centers.transpose();
  r.k = static_cast<int>(r.centers.rows());
  r.bic = best_bic;
  r.sse = best.sse;
  r.rounds = rounds;
  return r;
}

}  // namespace grounded::cluster
