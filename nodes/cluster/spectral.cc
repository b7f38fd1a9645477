#include "nodes/cluster/spectral.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

struct Pair {
  double mu = 0.0;
  Eigen::VectorXd z;
  int steps = 0;
};

Pair dense(const Eigen::MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  const Eigen::Index n = M.rows();
  // Ascending eigenvalues: the largest belongs to sqrt(d), the next is ours.
  return {es.eigenvalues()(n - 2), es.eigenvectors().col(n - 2), 0};
}

// Largest eigenpair of M restricted to the complement of the unit vector z1.
Pair lanczos(const Eigen::MatrixXd& M, const Eigen::VectorXd& z1, const SpectralOptions& o) {
  const Eigen::Index n = M.rows();
  const int m = static_cast<int>(std::min<Eigen::Index>(o.krylov_dimension, n - 1));
  auto deflate = [&](Eigen::VectorXd& v) { v -= z1 * z1.dot(v); };

  // Fixed pseudo-random start, so that no structure of the input is favoured.
  eval::Rng rng(0x5eed);
  Eigen::VectorXd start(n);
  for (Eigen::Index i = 0; i < n; ++i) start(i) = eval::uniform01(rng) - 0.5;
  deflate(start);
  start.normalize();

  Eigen::MatrixXd V(n, m + 1);
  Pair best;
  int total_steps = 0;
  for (int restart = 0; restart <= o.max_restarts; ++restart) {
    V.col(0) = start;
    Eigen::VectorXd alpha(m), beta(m);
    int steps = 0;
    bool converged = false;
    Eigen::VectorXd s;
    double theta = 0.0;
    for (int j = 0; j < m; ++j) {
      Eigen::VectorXd w = M * V.col(j);
      deflate(w);
      alpha(j) = V.col(j).dot(w);
      // Full reorthogonalisation, twice ("twice is enough", Parlett).
      for (int pass = 0; pass < 2; ++pass) {
        w -= V.leftCols(j + 1) * (V.leftCols(j + 1).transpose() * w);
        deflate(w);
      }
      beta(j) = w.norm();
      steps = j + 1;
      const bool invariant = beta(j) < 1e-13;
      if (!invariant) V.col(j + 1) = w / beta(j);
      if (invariant || steps % 5 == 0 || steps == m) {
        Eigen::MatrixXd T = Eigen::MatrixXd::Zero(steps, steps);
        for (int i = 0; i < steps; ++i) {
          T(i, i) = alpha(i);
          if (i + 1 < steps) T(i, i + 1) = T(i + 1, i) = beta(i);
        }
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
        theta = es.eigenvalues()(steps - 1);
        s = es.eigenvectors().col(steps - 1);
        if (invariant || std::abs(beta(j) * s(steps - 1)) < o.tolerance) {
          converged = true;
          break;
        }
      }
    }
    total_steps += steps;
    Eigen::VectorXd y = V.leftCols(steps) * s;
    deflate(y);
    y.normalize();
    best = {theta, y, total_steps};
    if (converged) break;
    start = y;  // explicit restart from the current Ritz vector
  }
  return best;
}

}  // namespace

SecondEigenpair second_eigenpair(const Eigen::MatrixXd& W, const SpectralOptions& o) {
  const Eigen::VectorXd d = W.rowwise().sum();
  const Eigen::VectorXd inv_sqrt = d.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd M = inv_sqrt.asDiagonal() * W * inv_sqrt.asDiagonal();
  const Eigen::VectorXd z1 = d.cwiseSqrt().normalized();
  const Pair p = W.rows() <= o.dense_limit ? dense(M) : lanczos(M, z1, o);
  SecondEigenpair out;
  out.lambda = 1.0 - p.mu;
  out.x = inv_sqrt.cwiseProduct(p.z);
  out.x /= std::sqrt(out.x.dot(d.cwiseProduct(out.x)));
  if (out.x(0) > 0.0) out.x = -out.x;
  out.lanczos_steps = p.steps;
  return out;
}

}  // namespace grounded::cluster
