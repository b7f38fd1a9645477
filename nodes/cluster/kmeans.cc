#include "nodes/cluster/kmeans.h"

#include <algorithm>
#include <limits>

namespace grounded::cluster {
namespace {

double squared_distance(const Eigen::MatrixXd& X, Eigen::Index i, const Eigen::MatrixXd& C,
                        Eigen::Index j) {
  return (X.col(i) - C.col(j)).squaredNorm();
}

// Nearest centre of item i; ties go to the lower index.
Eigen::Index nearest(const Eigen::MatrixXd& X, Eigen::Index i, const Eigen::MatrixXd& C,
                     double* distance) {
  Eigen::Index best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < C.cols(); ++j) {
    const double d = squared_distance(X, i, C, j);
    if (d < best_d) {
      best_d = d;
      best = j;
    }
  }
  if (distance) *distance = best_d;
  return best;
}

}  // namespace

Eigen::MatrixXd kmeans_plus_plus(const Eigen::MatrixXd& X, int k, Rng& rng, int candidates) {
  const Eigen::Index m = X.cols();
  std::vector<Eigen::Index> chosen;
  chosen.push_back(static_cast<Eigen::Index>(eval::uniform_below(rng, static_cast<std::uint64_t>(m))));
  std::vector<double> d2(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) d2[i] = squared_distance(X, i, X, chosen[0]);
  while (static_cast<int>(chosen.size()) < k) {
    double total = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) total += d2[i];
    if (total <= 0.0) break;  // every point coincides with a chosen centre
    Eigen::Index next = -1;
    for (int c = 0; c < std::max(1, candidates); ++c) {
      // The running sum stops at the first point whose cumulative weight
      // exceeds the draw; zero-weight points (chosen ones) never win.
      const double target = eval::uniform01(rng) * total;
      double acc = 0.0;
      Eigen::Index pick = -1;
      for (Eigen::Index i = 0; i < m; ++i) {
        acc += d2[i];
        if (d2[i] > 0.0) pick = i;
        if (d2[i] > 0.0 && acc > target) break;
      }
      if (next < 0 || d2[pick] > d2[next]) next = pick;
    }
    chosen.push_back(next);
    for (Eigen::Index i = 0; i < m; ++i) d2[i] = std::min(d2[i], squared_distance(X, i, X, next));
  }
  Eigen::MatrixXd C(X.rows(), static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t j = 0; j < chosen.size(); ++j) C.col(static_cast<Eigen::Index>(j)) = X.col(chosen[j]);
  return C;
}

KMeansResult kmeans_columns(const Eigen::MatrixXd& X, Eigen::MatrixXd centers,
                            const KMeansOptions& options) {
  const Eigen::Index m = X.cols();
  KMeansResult r;
  r.labels.assign(static_cast<std::size_t>(m), -1);
  for (int it = 0; it < std::max(1, options.max_iterations); ++it) {
    bool changed = false;
    for (Eigen::Index i = 0; i < m; ++i) {
      const int j = static_cast<int>(nearest(X, i, centers, nullptr));
      if (j != r.labels[i]) {
        r.labels[i] = j;
        changed = true;
      }
    }
    r.iterations = it + 1;
    // New centres = means; an emptied cluster is dropped and labels renumbered.
    const Eigen::Index k = centers.cols();
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(X.rows(), k);
    std::vector<int> counts(static_cast<std::size_t>(k), 0);
    for (Eigen::Index i = 0; i < m; ++i) {
      sums.col(r.labels[i]) += X.col(i);
      ++counts[r.labels[i]];
    }
    std::vector<int> renumber(static_cast<std::size_t>(k), -1);
    Eigen::Index kept = 0;
    double max_move = 0.0;
    Eigen::MatrixXd updated(X.rows(), k);
    for (Eigen::Index j = 0; j < k; ++j) {
      if (counts[j] == 0) continue;
      updated.col(kept) = sums.col(j) / counts[j];
      max_move = std::max(max_move, (updated.col(kept) - centers.col(j)).squaredNorm());
      renumber[j] = static_cast<int>(kept++);
    }
    centers = updated.leftCols(kept);
    for (int& l : r.labels) l = renumber[l];
    if (kept < k) changed = true;
    if (!changed) break;
    if (options.tolerance > 0.0 && max_move < options.tolerance) break;
  }
  // Report the assignment that matches the returned centres.
  r.sse = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) r.sse += squared_distance(X, i, centers, r.labels[i]);
  r.centers = std::move(centers);
  return r;
}

}  // namespace grounded::cluster
