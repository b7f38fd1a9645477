// Bayesian information criterion of a hard clustering under the identical
// spherical Gaussian model of X-means (Pelleg & Moore 2000, §3.2).
//
// R = items, K = clusters, M = dimensions, R_n = size of cluster n,
// p = (K - 1) + M*K + 1 free parameters (mixing weights, centres, one variance).
//
// pelleg_moore (default): the printed formula with its errata corrected
//   (Foglia & Hancock's derivation, see reference/algorithms.md §1.2):
//   sigma^2 = SSE / (M (R - K));
//   BIC = sum_n R_n ln(R_n / R) - R M/2 ln(2 pi sigma^2) - M (R - K)/2 - p/2 ln R.
//   R <= K (no variance estimate) gives -inf; sigma^2 = 0 with R > K gives +inf.
// pyclustering: pyclustering 0.10's variant, reproduced exactly, including its
//   penalty once PER CLUSTER:
//   sigma^2 = SSE / (R - K);
//   BIC = sum_n [R_n ln R_n - R_n ln R - R_n/2 ln 2 pi - R_n M/2 ln sigma^2 - (R_n - K)/2 - p/2 ln R].
//   R <= K or sigma^2 = 0 gives +inf (as pyclustering).
// Pure function; thread-safe.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

namespace grounded::cluster {

enum class BicVariant { pelleg_moore, pyclustering };

// Parses "pelleg_moore" / "pyclustering"; throws std::invalid_argument naming `bic` otherwise.
BicVariant parse_bic_variant(const std::string& name);

// X: d x R (items as columns); labels: per item 0..K-1; centers: d x K.
// Every cluster must be non-empty.
double bic(const Eigen::MatrixXd& X, std::span<const int> labels, const Eigen::MatrixXd& centers,
           BicVariant variant);

}  // namespace grounded::cluster
