#include "nodes/eval/agreement.h"

#include "nodes/eval/contingency.h"

namespace grounded::eval {
namespace {

double pairs(double n) { return n * (n - 1.0) / 2.0; }

}  // namespace

double adjusted_rand_index(std::span<const int> truth, std::span<const int> clusters) {
  const Contingency c = contingency(truth, clusters, "truth", "clusters");
  double sum_ij = 0.0, sum_a = 0.0, sum_b = 0.0;
  for (Eigen::Index i = 0; i < c.counts.rows(); ++i) {
    sum_a += pairs(c.counts.row(i).sum());
    for (Eigen::Index j = 0; j < c.counts.cols(); ++j) sum_ij += pairs(c.counts(i, j));
  }
  for (Eigen::Index j = 0; j < c.counts.cols(); ++j) sum_b += pairs(c.counts.col(j).sum());
  const double total = pairs(c.total);
  if (total <= 0.0) return 1.0;
  const double expected = sum_a * sum_b / total;
  const double max_index = 0.5 * (sum_a + sum_b);
  if (max_index == expected) return 1.0;  // both trivial (all singletons or one cluster)
  return (sum_ij - expected) / (max_index - expected);
}

Misclassified misclassified(std::span<const int> truth, std::span<const int> clusters) {
  const Contingency c = contingency(truth, clusters, "truth", "clusters");
  Misclassified out;
  out.cluster_labels = c.col_labels;
  for (Eigen::Index j = 0; j < c.counts.cols(); ++j) {
    Eigen::Index best = 0;
    c.counts.col(j).maxCoeff(&best);  // first maximum = smallest truth label on ties
    out.majority.push_back(c.row_labels[static_cast<std::size_t>(best)]);
  }
  for (int i : c.items) {
    std::size_t j = 0;
    while (c.col_labels[j] != clusters[i]) ++j;
    if (truth[i] != out.majority[j]) out.items.push_back(i);
  }
  return out;
}

double purity(std::span<const int> truth, std::span<const int> clusters) {
  const Contingency c = contingency(truth, clusters, "truth", "clusters");
  if (c.total <= 0.0) return 1.0;
  double correct = 0.0;
  for (Eigen::Index j = 0; j < c.counts.cols(); ++j) correct += c.counts.col(j).maxCoeff();
  return correct / c.total;
}

bool same_partition(std::span<const int> a, std::span<const int> b) {
  const Contingency c = contingency(a, b, "a", "b");
  for (Eigen::Index i = 0; i < c.counts.rows(); ++i) {
    if ((c.counts.row(i).array() > 0).count() > 1) return false;
  }
  for (Eigen::Index j = 0; j < c.counts.cols(); ++j) {
    if ((c.counts.col(j).array() > 0).count() > 1) return false;
  }
  return true;
}

}  // namespace grounded::eval
