// Sparse coding: Lee, Battle, Raina & Ng, NIPS 2007, Algorithm 1 (feature-sign
// search) and §3 (Lagrange dual for the bases), checked against Honglak Lee's
// l1ls_featuresign.m and l2ls_learn_basis_dual.m. Departures are listed in
// sparse_coding.h.
#include "nodes/learn/sparse_coding.h"

#include "nodes/numeric/matrix_checks.h"
#include "nodes/learn/knn.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace grounded::learn {
namespace {

// Solves H x = b for a small symmetric H: Cholesky when it is positive
// definite, otherwise the minimum-norm least-squares solution.
Eigen::VectorXd solve_symmetric(const Eigen::MatrixXd& H, const Eigen::VectorXd& b) {
  Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() == Eigen::Success) {
    Eigen::VectorXd x = llt.solve(b);
    if (x.allFinite()) return x;
  }
  return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(H).solve(b);
}

double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

}  // namespace

Eigen::VectorXd feature_sign_search(const Eigen::MatrixXd& A, const Eigen::VectorXd& y, double gamma,
                                    int max_iterations) {
  if (A.rows() != y.size())
    throw std::invalid_argument("feature_sign_search: bases have " + std::to_string(A.rows()) + " rows but y has " +
                                std::to_string(y.size()) + " entries");
  if (!(gamma >= 0) || !std::isfinite(gamma))
    throw std::invalid_argument("feature_sign_search: gamma must be >= 0, got " + std::to_string(gamma));
  if (!A.allFinite() || !y.allFinite()) throw std::invalid_argument("feature_sign_search: non-finite input");
  const Eigen::Index n = A.cols();
  const Eigen::MatrixXd AtA = A.transpose() * A;
  const Eigen::VectorXd Aty = A.transpose() * y;
  // Objective without the constant ½yᵀy.
  auto objective = [&](const Eigen::VectorXd& s) { return 0.5 * s.dot(AtA * s) - s.dot(Aty) + gamma * s.lpNorm<1>(); };
  const double tol = 1e-10 * std::max({1.0, gamma, Aty.cwiseAbs().maxCoeff()});

  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> active(static_cast<std::size_t>(n), false);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(n);
  bool select = true;
  for (int iter = 0; iter < max_iterations; ++iter) {
    Eigen::VectorXd grad = AtA * x - Aty;  // gradient of ½‖y − Ax‖²
    if (select) {
      // Step 2: activate the zero coefficient that most violates optimality.
      Eigen::Index best = -1;
      double best_value = gamma + tol;
      for (Eigen::Index i = 0; i < n; ++i)
        if (x(i) == 0 && std::abs(grad(i)) > best_value) {
          best = i;
          best_value = std::abs(grad(i));
        }
      if (best < 0) break;  // condition (b) holds and (a) held before: optimal
      theta(best) = grad(best) > 0 ? -1.0 : 1.0;
      active[std::size_t(best)] = true;
    }
    // Step 3: feature-sign step on the active set.
    std::vector<Eigen::Index> idx;
    for (Eigen::Index i = 0; i < n; ++i)
      if (active[std::size_t(i)]) idx.push_back(i);
    const Eigen::Index k = Eigen::Index(idx.size());
    Eigen::MatrixXd H(k, k);
    Eigen::VectorXd rhs(k), x_old(k);
    for (Eigen::Index a = 0; a < k; ++a) {
      for (Eigen::Index b = 0; b < k; ++b) H(a, b) = AtA(idx[std::size_t(a)], idx[std::size_t(b)]);
      rhs(a) = Aty(idx[std::size_t(a)]) - gamma * theta(idx[std::size_t(a)]);
      x_old(a) = x(idx[std::size_t(a)]);
    }
    const Eigen::VectorXd x_new = solve_symmetric(H, rhs);
    // Discrete line search over the new point and every zero crossing on the way.
    auto point = [&](double t, Eigen::Index zero) {
      Eigen::VectorXd full = x;
      for (Eigen::Index a = 0; a < k; ++a)
        full(idx[std::size_t(a)]) = a == zero ? 0.0 : x_old(a) + t * (x_new(a) - x_old(a));
      return full;
    };
    Eigen::VectorXd best_point = point(1.0, -1);
    double best_objective = objective(best_point);
    for (Eigen::Index a = 0; a < k; ++a) {
      if (x_old(a) != 0 && sign(x_new(a)) != sign(x_old(a))) {
        const double t = x_old(a) / (x_old(a) - x_new(a));
        const Eigen::VectorXd p = point(t, a);
        const double f = objective(p);
        if (f < best_objective) {
          best_objective = f;
          best_point = p;
        }
      }
    }
    x = best_point;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (active[std::size_t(i)] && x(i) == 0) active[std::size_t(i)] = false;
      theta(i) = sign(x(i));
    }
    // Optimality (a) on the non-zero coefficients, then (b) on the zero ones.
    grad = AtA * x - Aty;
    bool optimal_nonzero = true, optimal_zero = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (x(i) != 0) optimal_nonzero = optimal_nonzero && std::abs(grad(i) + gamma * sign(x(i))) <= tol;
      else optimal_zero = optimal_zero && std::abs(grad(i)) <= gamma + tol;
    }
    if (!optimal_nonzero) {
      select = false;
      continue;
    }
    if (optimal_zero) break;
    select = true;
  }
  return x;
}

Eigen::MatrixXd sparse_encode(const Eigen::MatrixXd& bases, const Eigen::MatrixXd& samples, double gamma) {
  if (samples.cols() != bases.rows())
    throw std::invalid_argument("sparse_encode: samples have " + std::to_string(samples.cols()) +
                                " features, the bases " + std::to_string(bases.rows()));
  numeric::require_usable(samples, "sparse_encode");
  Eigen::MatrixXd weights(samples.rows(), bases.cols());
  for (Eigen::Index r = 0; r < samples.rows(); ++r)
    weights.row(r) = feature_sign_search(bases, samples.row(r).transpose(), gamma).transpose();
  return weights;
}

Eigen::MatrixXd learn_bases_dual(const Eigen::MatrixXd& X, const Eigen::MatrixXd& S, double c,
                                 const Eigen::MatrixXd& initial) {
  if (S.cols() != X.cols() || initial.rows() != X.rows() || initial.cols() != S.rows())
    throw std::invalid_argument("learn_bases_dual: X is " + std::to_string(X.rows()) + "x" + std::to_string(X.cols()) +
                                ", S " + std::to_string(S.rows()) + "x" + std::to_string(S.cols()) + ", initial " +
                                std::to_string(initial.rows()) + "x" + std::to_string(initial.cols()));
  if (!(c > 0)) throw std::invalid_argument("learn_bases_dual: basis_norm c must be > 0, got " + std::to_string(c));
  std::vector<Eigen::Index> used;
  for (Eigen::Index j = 0; j < S.rows(); ++j)
    if (S.row(j).cwiseAbs().maxCoeff() > 0) used.push_back(j);
  Eigen::MatrixXd B = initial;
  const Eigen::Index M = Eigen::Index(used.size());
  if (M == 0) return B;
  Eigen::MatrixXd Su(M, S.cols()), Binit(X.rows(), M);
  for (Eigen::Index a = 0; a < M; ++a) {
    Su.row(a) = S.row(used[std::size_t(a)]);
    Binit.col(a) = initial.col(used[std::size_t(a)]);
  }
  const Eigen::MatrixXd SSt = Su * Su.transpose();
  const Eigen::MatrixXd XSt = X * Su.transpose();  // m × M
  const Eigen::MatrixXd XStTXSt = XSt.transpose() * XSt;

  // Dual objective to minimise (Lee's fobj_basis_dual, sign flipped, constant dropped):
  //   f(λ) = tr((SSᵀ + Λ)⁻¹ (XSᵀ)ᵀ XSᵀ) + c Σλ,  g = c − colnorms²(XSᵀ (SSᵀ+Λ)⁻¹),
  //   H = 2 (tempᵀ temp) ∘ (SSᵀ + Λ)⁻¹.
  struct Eval {
    bool ok = false;
    double f = 0;
    Eigen::VectorXd g;
    Eigen::MatrixXd H, inv;
  };
  auto evaluate = [&](const Eigen::VectorXd& lambda) {
    Eval e;
    Eigen::MatrixXd K = SSt;
    K.diagonal() += lambda;
    Eigen::LLT<Eigen::MatrixXd> llt(K);
    if (llt.info() != Eigen::Success) return e;
    e.inv = llt.solve(Eigen::MatrixXd::Identity(M, M));
    if (!e.inv.allFinite()) return e;
    e.f = (e.inv * XStTXSt).trace() + c * lambda.sum();
    const Eigen::MatrixXd temp = XSt * e.inv;
    e.g = Eigen::VectorXd::Constant(M, c) - temp.colwise().squaredNorm().transpose();
    e.H = 2.0 * (temp.transpose() * temp).cwiseProduct(e.inv);
    e.ok = std::isfinite(e.f);
    return e;
  };

  // Start as Lee does: diag(B_init \ XSᵀ − SSᵀ), kept strictly positive so that
  // SSᵀ + Λ is invertible even when S has dependent rows.
  const double scale = std::max(SSt.diagonal().maxCoeff(), std::numeric_limits<double>::min());
  Eigen::VectorXd lambda =
      (Binit.colPivHouseholderQr().solve(XSt) - SSt).diagonal().cwiseMax(1e-6 * scale);
  if (!lambda.allFinite()) lambda = Eigen::VectorXd::Constant(M, scale);
  Eval cur = evaluate(lambda);
  for (int guard = 0; !cur.ok && guard < 60; ++guard) cur = evaluate(lambda *= 2.0);
  if (!cur.ok) throw std::runtime_error("learn_bases_dual: could not find a feasible dual start");

  for (int it = 0; it < 500; ++it) {
    // Free variables: positive ones, and those at 0 that the gradient pushes up.
    std::vector<Eigen::Index> free;
    double projected = 0;
    for (Eigen::Index i = 0; i < M; ++i)
      if (lambda(i) > 0 || cur.g(i) < 0) {
        free.push_back(i);
        projected = std::max(projected, std::abs(cur.g(i)));
      }
    if (projected <= 1e-12 * c) break;
    const Eigen::Index F = Eigen::Index(free.size());
    Eigen::MatrixXd HF(F, F);
    Eigen::VectorXd gF(F);
    for (Eigen::Index a = 0; a < F; ++a) {
      gF(a) = cur.g(free[std::size_t(a)]);
      for (Eigen::Index b = 0; b < F; ++b) HF(a, b) = cur.H(free[std::size_t(a)], free[std::size_t(b)]);
    }
    Eigen::VectorXd dF;
    Eigen::LLT<Eigen::MatrixXd> llt(HF);
    if (llt.info() == Eigen::Success) dF = -llt.solve(gF);
    if (dF.size() != F || !dF.allFinite() || dF.dot(gF) >= 0) dF = -gF;
    Eigen::VectorXd d = Eigen::VectorXd::Zero(M);
    for (Eigen::Index a = 0; a < F; ++a) d(free[std::size_t(a)]) = dF(a);
    bool moved = false;
    for (double step = 1.0; step > 1e-20; step *= 0.5) {
      const Eigen::VectorXd trial = (lambda + step * d).cwiseMax(0.0);
      const Eval e = evaluate(trial);
      if (e.ok && e.f <= cur.f + 1e-4 * cur.g.dot(trial - lambda)) {
        moved = (trial - lambda).cwiseAbs().maxCoeff() > 0;
        lambda = trial;
        cur = e;
        break;
      }
    }
    if (!moved) break;
  }
  const Eigen::MatrixXd Bt = cur.inv * XSt.transpose();  // M × m
  for (Eigen::Index a = 0; a < M; ++a) B.col(used[std::size_t(a)]) = Bt.row(a).transpose();
  return B;
}

SparseCodingModel train_sparse_coding(const Eigen::MatrixXd& samples, const SparseCodingOptions& options) {
  if (samples.rows() < 1 || samples.cols() < 1)
    throw std::invalid_argument("sparse_coding: need at least one sample row with at least one feature");
  if (options.bases < 1) throw std::invalid_argument("sparse_coding: bases must be >= 1, got " + std::to_string(options.bases));
  if (!(options.gamma >= 0) || !std::isfinite(options.gamma))
    throw std::invalid_argument("sparse_coding: gamma must be >= 0, got " + std::to_string(options.gamma));
  if (!(options.basis_norm > 0))
    throw std::invalid_argument("sparse_coding: basis_norm must be > 0, got " + std::to_string(options.basis_norm));
  if (options.iterations < 1)
    throw std::invalid_argument("sparse_coding: iterations must be >= 1, got " + std::to_string(options.iterations));
  numeric::require_usable(samples, "sparse_coding");
  const Eigen::MatrixXd X = samples.transpose();  // m × N, Lee's layout
  double gamma = options.gamma;
  if (options.gamma_scale == GammaScale::DataSd) {
    // Constant rows have s.d. 0 and get no L1 weight: plain least squares, no division.
    const double mean = X.mean();
    gamma *= std::sqrt((X.array() - mean).square().mean());
  }
  const Eigen::Index m = X.rows();

  // Lee's initialisation: uniform in [-0.5, 0.5), centred per basis, unit norm.
  std::mt19937_64 rng(options.seed);
  Eigen::MatrixXd B(m, options.bases);
  for (Eigen::Index i = 0; i < B.size(); ++i) B.data()[i] = double(rng() >> 11) * 0x1.0p-53 - 0.5;
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    if (m > 1) B.col(j).array() -= B.col(j).mean();
    const double norm = B.col(j).norm();
    B.col(j) *= norm > 0 ? std::sqrt(options.basis_norm) / norm : 0.0;
    if (norm == 0) B(0, j) = std::sqrt(options.basis_norm);
  }
  auto objective = [&](const Eigen::MatrixXd& S) {
    return 0.5 * (X - B * S).squaredNorm() + gamma * S.cwiseAbs().sum();
  };
  SparseCodingModel model;
  model.l1_weight = gamma;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::MatrixXd S = sparse_encode(B, samples, gamma).transpose();  // n × N
    B = learn_bases_dual(X, S, options.basis_norm, B);
    const double f = objective(S);
    model.iterations = it + 1;
    // (The first alternation has nothing to compare with: inf - f <= tol * inf would stop there.)
    if (std::isfinite(previous) && previous - f <= options.tolerance * std::abs(previous)) break;
    previous = f;
  }
  model.bases = B;
  model.weights = sparse_encode(B, samples, gamma);
  model.objective = objective(model.weights.transpose());
  return model;
}

std::vector<int> sparse_coding_classify(const SparseCodingModel& model, std::span<const int> labels,
                                        const Eigen::MatrixXd& queries) {
  return knn_predict(model.weights, labels, sparse_encode(model.bases, queries, model.l1_weight), 1);
}

}  // namespace grounded::learn
