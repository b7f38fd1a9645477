// The second generalised eigenpair of a graph, the core of Shi & Malik's
// normalised cut: solve (D - W) x = lambda D x, D = diag(W 1), for the second
// smallest lambda. Equivalently, with z = D^{1/2} x, find the second LARGEST
// eigenpair (mu = 1 - lambda) of M = D^{-1/2} W D^{-1/2}; its largest pair is
// known in closed form (mu = 1, z = sqrt(d) / |sqrt(d)|), so z is sought in
// the orthogonal complement of that vector.
//
// Solvers: dense (Eigen::SelfAdjointEigenSolver on M, exact, O(n^3)) for small
// graphs; Lanczos with full reorthogonalisation and explicit restarts against
// the known top vector for large ones (about 0.1-0.3 s at n = 2000, where the
// dense solve takes seconds). The Lanczos start vector is fixed, so results are
// deterministic. Not thread-safe only in the sense that it allocates; no state.
#pragma once

#include <Eigen/Core>

namespace grounded::cluster {

struct SecondEigenpair {
  double lambda = 0.0;  // second smallest generalised eigenvalue of (D - W, D)
  Eigen::VectorXd x;    // its eigenvector, D-normalised (x' D x = 1); sign: x(0) <= 0
  int lanczos_steps = 0;  // 0 when the dense solver was used
};

struct SpectralOptions {
  int dense_limit = 300;        // n at or below which the dense solver is used
  int krylov_dimension = 120;   // Lanczos basis size before a restart
  int max_restarts = 20;
  double tolerance = 1e-10;     // Ritz residual |M y - mu y| accepted as converged
};

// W: symmetric, non-negative, n >= 2, every degree > 0 (a connected graph; the
// caller splits off components first). The diagonal is used as given.
SecondEigenpair second_eigenpair(const Eigen::MatrixXd& W, const SpectralOptions& options = {});

}  // namespace grounded::cluster
