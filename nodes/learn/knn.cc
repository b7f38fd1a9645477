// k-NN: Cover & Hart 1967; conventions of sklearn.neighbors (brute force,
// uniform weights). See knn.h.
#include "nodes/learn/knn.h"

#include "nodes/numeric/matrix_checks.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace grounded::learn {
namespace {

void check_k(const Eigen::MatrixXd& train, int k) {
  if (k < 1 || k > train.rows())
    throw std::invalid_argument("knn: k must be in 1.." + std::to_string(train.rows()) + " (training rows), got " +
                                std::to_string(k));
}

}  // namespace

std::vector<int> nearest_neighbors(const Eigen::MatrixXd& train, const Eigen::Ref<const Eigen::RowVectorXd>& query,
                                   int k) {
  check_k(train, k);
  if (query.size() != train.cols())
    throw std::invalid_argument("knn: query has " + std::to_string(query.size()) + " features, training rows have " +
                                std::to_string(train.cols()));
  std::vector<double> dist(static_cast<std::size_t>(train.rows()));
  for (Eigen::Index i = 0; i < train.rows(); ++i) {
    double s = 0;
    for (Eigen::Index j = 0; j < train.cols(); ++j) {
      const double d = train(i, j) - query(j);
      s += d * d;
    }
    dist[std::size_t(i)] = s;
  }
  std::vector<int> order(dist.size());
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    return dist[std::size_t(a)] != dist[std::size_t(b)] ? dist[std::size_t(a)] < dist[std::size_t(b)] : a < b;
  });
  order.resize(std::size_t(k));
  return order;
}

std::vector<int> knn_predict(const Eigen::MatrixXd& train, std::span<const int> labels, const Eigen::MatrixXd& queries,
                             int k, KnnTies ties) {
  if (labels.size() != std::size_t(train.rows()))
    throw std::invalid_argument("knn: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(train.rows()) + " training rows");
  if (queries.cols() != train.cols())
    throw std::invalid_argument("knn: queries have " + std::to_string(queries.cols()) + " features, training rows have " +
                                std::to_string(train.cols()));
  check_k(train, k);
  numeric::require_usable(train, "knn: training data");
  numeric::require_usable(queries, "knn: queries");
  std::vector<int> out(static_cast<std::size_t>(queries.rows()));
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    // label -> (votes, rank of its nearest neighbour); ordered: the first maximum is the smallest label
    std::map<int, std::pair<int, int>> votes;
    const std::vector<int> nearest = nearest_neighbors(train, queries.row(q), k);
    for (int rank = 0; rank < int(nearest.size()); ++rank)  // a label keeps the rank it first appears at
      ++votes.try_emplace(labels[std::size_t(nearest[std::size_t(rank)])], 0, rank).first->second.first;
    int best = 0, best_votes = -1, best_rank = 0;
    for (const auto& [label, tally] : votes) {
      const auto [n, rank] = tally;
      if (n > best_votes || (n == best_votes && ties == KnnTies::nearest && rank < best_rank)) {
        best = label;
        best_votes = n;
        best_rank = rank;
      }
    }
    out[std::size_t(q)] = best;
  }
  return out;
}

}  // namespace grounded::learn
