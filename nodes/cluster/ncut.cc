#include "nodes/cluster/ncut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "nodes/cluster/validate.h"
#include "nodes/numeric/matrix_checks.h"

namespace grounded::cluster {
namespace {

void check(const Eigen::MatrixXd& W, const NcutOptions& o) {
  require_square(W, "similarity");
  if (W.rows() == 0) throw std::invalid_argument("similarity: empty matrix");
  numeric::require_usable(W, "similarity");  // degrees and volumes sum up to n^2 entries
  const double scale = std::max(1.0, W.cwiseAbs().maxCoeff());
  // The first bad entry in row order; the message is built only then (the experience study
  // checks matrices of up to 2000 x 2000 thousands of times).
  const auto at = [](Eigen::Index r, Eigen::Index c) {
    return " at row " + std::to_string(r) + ", column " + std::to_string(c);
  };
  for (Eigen::Index r = 0; r < W.rows(); ++r) {
    for (Eigen::Index c = 0; c < W.cols(); ++c) {
      if (W(r, c) < 0.0) throw std::invalid_argument("similarity: negative value" + at(r, c));
      if (c > r && std::abs(W(r, c) - W(c, r)) > 1e-9 * scale) {
        throw std::invalid_argument("similarity: not symmetric" + at(r, c));
      }
    }
  }
  if (!(o.alpha > 0.0)) throw std::invalid_argument("alpha: must be > 0, got " + std::to_string(o.alpha));
  if (!(o.beta >= 0.0 && o.beta <= 1.0)) {
    throw std::invalid_argument("beta: must be in [0, 1], got " + std::to_string(o.beta));
  }
}

// Connected component of position 0 (edges = off-diagonal W > 0).
std::vector<char> component_of_first(const Eigen::MatrixXd& W) {
  const Eigen::Index n = W.rows();
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Index> stack = {0};
  seen[0] = 1;
  while (!stack.empty()) {
    const Eigen::Index i = stack.back();
    stack.pop_back();
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!seen[j] && j != i && W(i, j) > 0.0) {
        seen[j] = 1;
        stack.push_back(j);
      }
    }
  }
  return seen;
}

}  // namespace

Bipartition best_bipartition(const Eigen::MatrixXd& W, const SpectralOptions& options) {
  const Eigen::Index n = W.rows();
  Bipartition b;
  const std::vector<char> reach = component_of_first(W);
  if (std::find(reach.begin(), reach.end(), 0) != reach.end()) {
    for (Eigen::Index i = 0; i < n; ++i) (reach[i] ? b.first : b.second).push_back(static_cast<int>(i));
    b.ncut = 0.0;
    return b;
  }

  const SecondEigenpair e = second_eigenpair(W, options);
  b.lambda = e.lambda;
  b.x = e.x;
  const Eigen::VectorXd d = W.rowwise().sum();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return e.x(a) < e.x(c); });

  // Sweep A = the t+1 smallest: cut and assoc updated per item, O(n^2) in all.
  const double total = d.sum();
  Eigen::VectorXd into_a = Eigen::VectorXd::Zero(n);  // sum over a in A of W(a, j)
  double cut = 0.0, assoc_a = 0.0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Index best_t = 0;
  for (Eigen::Index t = 0; t + 1 < n; ++t) {
    const int i = order[t];
    cut += d(i) - W(i, i) - 2.0 * into_a(i);
    into_a += W.col(i);
    assoc_a += d(i);
    if (e.x(order[t]) == e.x(order[t + 1])) continue;  // not a threshold between distinct values
    const double ncut = cut / assoc_a + cut / (total - assoc_a);
    if (ncut < best) {
      best = ncut;
      best_t = t;
    }
  }
  if (!std::isfinite(best)) {  // x constant: no threshold; report the trivial "no split"
    b.first.resize(static_cast<std::size_t>(n));
    std::iota(b.first.begin(), b.first.end(), 0);
    b.ncut = std::numeric_limits<double>::max();
    return b;
  }
  std::vector<char> in_a(static_cast<std::size_t>(n), 0);
  for (Eigen::Index t = 0; t <= best_t; ++t) in_a[order[t]] = 1;
  for (Eigen::Index i = 0; i < n; ++i) {
    (in_a[i] == in_a[0] ? b.first : b.second).push_back(static_cast<int>(i));
  }
  b.ncut = std::max(best, 0.0);
  return b;
}

NcutResult recursive_ncut(const Eigen::MatrixXd& W, const NcutOptions& o) {
  check(W, o);
  const Eigen::Index n = W.rows();
  const double min_size = o.beta * static_cast<double>(n);
  NcutResult r;
  r.labels.assign(static_cast<std::size_t>(n), -1);
  NcutNode root;
  root.items.resize(static_cast<std::size_t>(n));
  std::iota(root.items.begin(), root.items.end(), 0);
  r.tree.push_back(std::move(root));

  // Depth-first, left first, so that leaf labels follow the tree.
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const std::vector<int> items = r.tree[id].items;
    const auto m = static_cast<Eigen::Index>(items.size());
    const bool big_enough = m >= 2 && (id == 0 || static_cast<double>(m) >= min_size);
    bool split = false;
    if (big_enough) {
      Eigen::MatrixXd sub(m, m);
      for (Eigen::Index c = 0; c < m; ++c) {  // column by column: both matrices are column-major
        for (Eigen::Index a = 0; a < m; ++a) sub(a, c) = W(items[a], items[c]);
      }
      if (o.diagonal == NcutDiagonal::ignore) sub.diagonal().setZero();
      const Bipartition b = best_bipartition(sub, o.spectral);
      r.tree[id].tried = true;
      r.tree[id].ncut = b.ncut;
      r.tree[id].lambda = b.lambda;
      if (!b.second.empty() && b.ncut < o.alpha) {
        split = true;
        for (const std::vector<int>* side : {&b.first, &b.second}) {
          NcutNode child;
          child.parent = id;
          for (int p : *side) child.items.push_back(items[p]);
          r.tree.push_back(std::move(child));
        }
        const int left = static_cast<int>(r.tree.size()) - 2;
        r.tree[id].left = left;
        r.tree[id].right = left + 1;
        stack.push_back(left + 1);
        stack.push_back(left);
      }
    }
    if (!split) {
      r.tree[id].label = r.k++;
      for (int i : items) r.labels[i] = r.tree[id].label;
    }
  }
  return r;
}

}  // namespace grounded::cluster
