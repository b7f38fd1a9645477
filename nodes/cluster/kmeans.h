// Lloyd's k-means with k-means++ seeding (Arthur & Vassilvitskii 2007), the
// inner step of X-means (xmeans.h).
//
// Layout: these functions take points as COLUMNS (d x m, one item per column)
// so that distance loops run over contiguous memory; xmeans() transposes its
// rows-are-items input once. Departures from textbook Lloyd, both as
// pyclustering does them: a cluster that loses all its points is dropped (so a
// result may have fewer centres than it started with), and the seeding can draw
// several D^2-weighted candidates per centre and keep the farthest ("greedy"
// k-means++, pyclustering's kmeans_plusplus_initializer with `candidates`).
// Determinism: assignment ties go to the lower centre index; all randomness
// comes from the generator passed in. Not thread-safe for a shared generator.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nodes/eval/rng.h"

namespace grounded::cluster {

using Rng = eval::Rng;

struct KMeansOptions {
  int max_iterations = 200;  // Lloyd iterations at most
  double tolerance = 0.0;    // stop when every centre moves less than this SQUARED distance;
                             // 0 = run until no assignment changes (exact convergence)
};

struct KMeansResult {
  Eigen::MatrixXd centers;  // d x k, k <= the number of starting centres (empty clusters dropped)
  std::vector<int> labels;  // per item, 0..k-1
  double sse = 0.0;         // sum of squared distances of items to their centre
  int iterations = 0;
};

// k-means++ seeding of k centres among the columns of X: the first uniformly,
// each next one the farthest of `candidates` draws with probability
// proportional to D^2 (candidates = 1 is plain k-means++). Returns fewer than k
// centres when X has fewer than k distinct points.
Eigen::MatrixXd kmeans_plus_plus(const Eigen::MatrixXd& X, int k, Rng& rng, int candidates = 1);

// Lloyd iterations from the given d x k centres (k >= 1, X non-empty).
KMeansResult kmeans_columns(const Eigen::MatrixXd& X, Eigen::MatrixXd centers,
                            const KMeansOptions& options = {});

}  // namespace grounded::cluster
