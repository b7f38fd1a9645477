#include "nodes/eval/information.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace grounded::eval {
namespace {

std::vector<double> row_sums(const Eigen::MatrixXd& m) {
  std::vector<double> s(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) s[i] = m.row(i).sum();
  return s;
}

std::vector<double> col_sums(const Eigen::MatrixXd& m) {
  std::vector<double> s(static_cast<std::size_t>(m.cols()));
  for (Eigen::Index j = 0; j < m.cols(); ++j) s[j] = m.col(j).sum();
  return s;
}

}  // namespace

double entropy_of_counts(std::span<const double> counts) {
  double total = 0.0;
  for (double c : counts) total += c;
  if (total <= 0.0) return 0.0;
  double h = 0.0;
  for (double c : counts) {
    if (c > 0.0) h -= (c / total) * std::log2(c / total);
  }
  return h;
}

double entropy(std::span<const int> labels) {
  const Contingency c = contingency(labels, labels, "labels", "labels");
  const std::vector<double> counts = row_sums(c.counts);
  return entropy_of_counts(counts);
}

double mutual_information(const Contingency& c) {
  if (c.total <= 0.0) return 0.0;
  const std::vector<double> a = row_sums(c.counts);
  const std::vector<double> b = col_sums(c.counts);
  double mi = 0.0;
  for (Eigen::Index i = 0; i < c.counts.rows(); ++i) {
    for (Eigen::Index j = 0; j < c.counts.cols(); ++j) {
      const double nij = c.counts(i, j);
      if (nij > 0.0) mi += (nij / c.total) * std::log2(c.total * nij / (a[i] * b[j]));
    }
  }
  return std::max(mi, 0.0);  // rounding can leave -1e-17 for independent labellings
}

double mutual_information(std::span<const int> a, std::span<const int> b) {
  return mutual_information(contingency(a, b));
}

double information_gain(std::span<const int> truth, std::span<const int> clusters) {
  const Contingency c = contingency(truth, clusters, "truth", "clusters");
  // H(O) - sum_i |O_i|/|O| H(O_i), written out as in the thesis.
  const std::vector<double> y = row_sums(c.counts);
  double conditional = 0.0;
  for (Eigen::Index j = 0; j < c.counts.cols(); ++j) {
    std::vector<double> in_cluster(c.counts.col(j).data(), c.counts.col(j).data() + c.counts.rows());
    conditional += c.counts.col(j).sum() / c.total * entropy_of_counts(in_cluster);
  }
  return c.total > 0.0 ? std::max(entropy_of_counts(y) - conditional, 0.0) : 0.0;
}

double nmi(const Contingency& c, NmiNormalization norm) {
  if (c.counts.rows() <= 1 && c.counts.cols() <= 1) return 1.0;
  const double mi = mutual_information(c);
  if (mi <= 0.0) return 0.0;
  const std::vector<double> a = row_sums(c.counts);
  const std::vector<double> b = col_sums(c.counts);
  const double ha = entropy_of_counts(a);
  const double hb = entropy_of_counts(b);
  double d = 0.0;
  switch (norm) {
    case NmiNormalization::geometric: d = std::sqrt(ha * hb); break;
    case NmiNormalization::arithmetic: d = 0.5 * (ha + hb); break;
    case NmiNormalization::min: d = std::min(ha, hb); break;
    case NmiNormalization::max: d = std::max(ha, hb); break;
  }
  return d > 0.0 ? std::min(mi / d, 1.0) : 0.0;
}

double nmi(std::span<const int> a, std::span<const int> b, NmiNormalization norm) {
  return nmi(contingency(a, b), norm);
}

double expected_mutual_information(const Contingency& c) {
  const double n = c.total;
  if (n <= 0.0) return 0.0;
  const std::vector<double> a = row_sums(c.counts);
  const std::vector<double> b = col_sums(c.counts);
  const double lgn = std::lgamma(n + 1.0);
  double emi = 0.0;
  for (double ai : a) {
    for (double bj : b) {
      const double lo = std::max(1.0, ai + bj - n);
      const double hi = std::min(ai, bj);
      // log of the hypergeometric normaliser a! b! (n-a)! (n-b)! / n!
      const double lnorm = std::lgamma(ai + 1.0) + std::lgamma(bj + 1.0) +
                           std::lgamma(n - ai + 1.0) + std::lgamma(n - bj + 1.0) - lgn;
      for (double nij = lo; nij <= hi; nij += 1.0) {
        const double lp = lnorm - std::lgamma(nij + 1.0) - std::lgamma(ai - nij + 1.0) -
                          std::lgamma(bj - nij + 1.0) - std::lgamma(n - ai - bj + nij + 1.0);
        emi += nij / n * std::log(n * nij / (ai * bj)) * std::exp(lp);
      }
    }
  }
  return emi / std::numbers::ln2;
}

double expected_mutual_information(std::span<const int> a, std::span<const int> b) {
  return expected_mutual_information(contingency(a, b));
}

}  // namespace grounded::eval
