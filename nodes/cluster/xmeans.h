// X-means: k-means that estimates the number of clusters (Pelleg & Moore 2000).
//
// Algorithm: start from k_min centres (k-means++ seeded, or given), then repeat
//   improve-params:    Lloyd k-means on all points from the current centres;
//   improve-structure: for each cluster in index order, run 2-means on its
//                      points only (k-means++ seeded; `split_tries` times, the
//                      children of the best BIC kept) and keep the two children
//                      when their BIC (bic.h, on the region's points) is
//                      STRICTLY greater than the parent's, while the total
//                      stays <= k_max (free centres go to clusters in index
//                      order, as pyclustering);
// until no cluster splits or k_max is reached.
// Where it departs from the paper: no kd-tree (exact distances; n is small);
// a split is decided on the region alone. With bic = pelleg_moore the output is,
// as in the paper, the model with the best GLOBAL BIC among those visited
// (ties keep the earlier, smaller model); with bic = pyclustering it is the last
// model, as pyclustering's pure-Python xmeans, whose cluster counts it
// reproduces. Children are seeded like pyclustering's (k-means++ keeping the
// farthest of 5 D^2-weighted candidates), but not with its random numbers.
//
// Degenerate inputs: duplicate points are fine (a region whose points all
// coincide never splits); at most as many clusters as distinct points, so
// k_max > n and k_min > n are allowed; 1-D data is a 1-column matrix.
// Determinism: all randomness from `seed` (std::mt19937_64); same input and
// options give bit-identical output. Thread-safe (no shared state).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "nodes/cluster/bic.h"

namespace grounded::cluster {

struct XMeansOptions {
  int k_min = 1;                      // K_min, clusters to start from
  int k_max = 20;                     // K_max, upper bound on clusters (pyclustering's default)
  BicVariant bic = BicVariant::pelleg_moore;
  std::uint64_t seed = 0;             // k-means++ seeding
  int candidates = 5;                 // k-means++ candidates per centre (pyclustering: 5)
  // 2-means runs per split test, from fresh k-means++ seeds; the children with the best BIC
  // are tested. One run (the paper's, pyclustering's) decides a split on whichever local
  // optimum its seeds fall into: on 1 000 chapter-4 pushes from one class, one such optimum
  // (an outlier split) is kept and another (the natural halving) refused, so at some seeds
  // X-means stops at one class. 1 gives the same results as before this option.
  int split_tries = 1;
  int max_iterations = 200;           // Lloyd iterations per k-means run
  double tolerance = 0.0;             // squared centre move that stops Lloyd; 0 = exact
                                      // convergence (pyclustering's default is 0.025)
  std::optional<Eigen::MatrixXd> initial_centers = std::nullopt;  // rows = centres, replaces the k_min seeding
};

struct XMeansResult {
  std::vector<int> labels;   // per point (row), 0..k-1
  Eigen::MatrixXd centers;   // k x d, row j = centre of cluster j
  int k = 0;                 // number of clusters
  double bic = 0.0;          // global BIC of the returned model (chosen variant)
  double sse = 0.0;          // total within-cluster sum of squared distances
  int rounds = 0;            // improve-params/improve-structure rounds run
};

// points: rows = items, columns = dimensions. Throws std::invalid_argument for
// an empty matrix, NaN/inf ("points: NaN at row r, column c"), a value beyond
// +-1e150 (its squared distances would overflow: numeric/matrix_checks.h), k_min < 1,
// k_max < k_min, split_tries < 1, or initial centres of the wrong width.
XMeansResult xmeans(const Eigen::MatrixXd& points, const XMeansOptions& options = {});

}  // namespace grounded::cluster
