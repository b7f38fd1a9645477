#include "nodes/cluster/ncut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "nodes/eval/rng.h"
#include "tests/nodes/eval/python_peer.h"

namespace grounded::cluster {
namespace {

// reference/algorithms.md §2.3: two triangles joined by a 0.1 bridge.
Eigen::MatrixXd triangles() {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(6, 6);
  W.topLeftCorner(3, 3).setOnes();
  W.bottomRightCorner(3, 3).setOnes();
  W.diagonal().setZero();
  W(2, 3) = W(3, 2) = 0.1;
  return W;
}

Eigen::MatrixXd gaussian_affinity(const std::vector<double>& p, double two_sigma2) {
  const auto n = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd W(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) W(i, j) = std::exp(-(p[i] - p[j]) * (p[i] - p[j]) / two_sigma2);
  }
  return W;
}

// Points on a line in groups; group g at offset[g], spread 0.3.
Eigen::MatrixXd grouped(const std::vector<double>& offsets, int per_group, std::uint64_t seed) {
  eval::Rng rng(seed);
  std::vector<double> p;
  for (double o : offsets) {
    for (int i = 0; i < per_group; ++i) p.push_back(o + 0.3 * (eval::uniform01(rng) - 0.5));
  }
  return gaussian_affinity(p, 2.0);
}

TEST(Ncut, TwoTrianglesPublicVector) {
  const Bipartition b = best_bipartition(triangles());
  EXPECT_NEAR(b.lambda, 0.0314065796, 1e-10);
  const std::vector<double> x = {-0.292491, -0.292491, -0.274119, 0.274119, 0.292491, 0.292491};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(b.x(i), x[i], 1e-6) << i;
  EXPECT_NEAR(b.ncut, 0.032786885246, 1e-12);
  EXPECT_EQ(b.first, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(b.second, (std::vector<int>{3, 4, 5}));
}

TEST(Ncut, OneDimensionalPointsPublicVector) {
  const Eigen::MatrixXd W0 = gaussian_affinity({0, 0.3, 0.5, 1.1, 3.0, 3.2, 3.9, 5.5}, 2.0);
  Eigen::MatrixXd W = W0;
  W.diagonal().setZero();
  const Bipartition b = best_bipartition(W);
  EXPECT_NEAR(b.lambda, 0.1038555711, 1e-9);
  const std::vector<double> x = {-0.205613, -0.200690, -0.195047, -0.153743,
                                 0.295151,  0.313492,  0.344859,  0.372204};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(b.x(i), x[i], 1e-6) << i;
  EXPECT_NEAR(b.ncut, 0.112085478970, 1e-11);
  EXPECT_EQ(b.first, (std::vector<int>{0, 1, 2, 3}));
  // Default options ignore the diagonal, so W0 (W_ii = 1) gives the same root cut.
  const NcutResult r = recursive_ncut(W0);
  EXPECT_NEAR(r.tree[0].ncut, 0.112085478970, 1e-11);
}

TEST(Ncut, KeepingTheDiagonalChangesNcut) {
  Eigen::MatrixXd W = triangles();
  W.diagonal().setOnes();
  const NcutResult keep = recursive_ncut(W, {.diagonal = NcutDiagonal::keep});
  const NcutResult ignore = recursive_ncut(W);
  EXPECT_NEAR(ignore.tree[0].ncut, 0.2 / 6.1, 1e-12);
  EXPECT_NEAR(keep.tree[0].ncut, 0.2 / 9.1, 1e-12);  // assoc grows by 3 per side
}

TEST(Ncut, RecursionFollowsBetaOfTheInitialSet) {
  // Two pairs of groups: pairs 20 apart, groups within a pair 4 apart.
  const Eigen::MatrixXd W = grouped({0, 4, 20, 24}, 25, 1);
  const NcutResult deep = recursive_ncut(W, {.beta = 0.40});
  EXPECT_EQ(deep.k, 4);
  for (int g = 0; g < 4; ++g) {
    for (int i = 0; i < 25; ++i) EXPECT_EQ(deep.labels[g * 25 + i], g) << "item " << g * 25 + i;
  }
  const NcutResult shallow = recursive_ncut(W, {.beta = 0.60});
  EXPECT_EQ(shallow.k, 2);
  EXPECT_EQ(shallow.labels[0], 0);
  EXPECT_EQ(shallow.labels[99], 1);
  // Tree: root -> two inner nodes of 50 -> four leaves of 25 (deep case).
  ASSERT_EQ(deep.tree.size(), 7u);
  EXPECT_EQ(deep.tree[0].items.size(), 100u);
  int leaves = 0;
  for (std::size_t i = 0; i < deep.tree.size(); ++i) {
    const NcutNode& node = deep.tree[i];
    if (node.parent >= 0) {
      EXPECT_LT(node.parent, static_cast<int>(i));
    }
    if (node.label >= 0) {
      ++leaves;
      EXPECT_EQ(node.items.size(), 25u);
      EXPECT_EQ(node.left, -1);
    } else {
      EXPECT_TRUE(node.tried);
      EXPECT_LT(node.ncut, 0.995);
    }
  }
  EXPECT_EQ(leaves, 4);
}

TEST(Ncut, AllEqualEdgesStayOneCluster) {
  // skimage's test_ncut_stable_subgraph: any split of K_n has Ncut = n/(n-1) > alpha.
  Eigen::MatrixXd W = Eigen::MatrixXd::Constant(8, 8, 0.7);
  for (NcutDiagonal d : {NcutDiagonal::ignore, NcutDiagonal::keep}) {
    const NcutResult r = recursive_ncut(W, {.diagonal = d});
    EXPECT_EQ(r.k, 1);
    EXPECT_EQ(r.labels, std::vector<int>(8, 0));
  }
}

TEST(Ncut, DisconnectedGraphSplitsComponentsFirst) {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(5, 5);
  W(0, 2) = W(2, 0) = 1.0;  // {0, 2} and {1, 3}, node 4 isolated
  W(1, 3) = W(3, 1) = 1.0;
  const NcutResult r = recursive_ncut(W, {.beta = 0.0});
  EXPECT_EQ(r.tree[0].ncut, 0.0);
  EXPECT_EQ(r.labels[0], r.labels[2]);
  EXPECT_EQ(r.labels[1], r.labels[3]);
  EXPECT_NE(r.labels[0], r.labels[1]);
  EXPECT_NE(r.labels[4], r.labels[1]);
  EXPECT_EQ(r.labels[0], 0);
}

TEST(Ncut, OneItem) {
  const NcutResult r = recursive_ncut(Eigen::MatrixXd::Ones(1, 1));
  EXPECT_EQ(r.k, 1);
  EXPECT_EQ(r.labels, std::vector<int>{0});
}

TEST(Ncut, LanczosAgreesWithDenseSolver) {
  const Eigen::MatrixXd W = grouped({0, 1.5, 3.5}, 60, 4);
  Eigen::MatrixXd Wz = W;
  Wz.diagonal().setZero();
  const SecondEigenpair dense = second_eigenpair(Wz, {.dense_limit = 1000});
  const SecondEigenpair lanczos = second_eigenpair(Wz, {.dense_limit = 0});
  EXPECT_EQ(dense.lanczos_steps, 0);
  EXPECT_GT(lanczos.lanczos_steps, 0);
  EXPECT_NEAR(lanczos.lambda, dense.lambda, 1e-10);
  EXPECT_LT((lanczos.x - dense.x).cwiseAbs().maxCoeff(), 1e-7);
  // And the whole recursion gives the same labels.
  NcutOptions a, b;
  a.spectral.dense_limit = 1000;
  b.spectral.dense_limit = 0;
  EXPECT_EQ(recursive_ncut(W, a).labels, recursive_ncut(W, b).labels);
}

TEST(Ncut, BadInputNamesRowAndColumn) {
  Eigen::MatrixXd W = triangles();
  W(4, 1) = std::numeric_limits<double>::quiet_NaN();
  auto message = [](const Eigen::MatrixXd& m, const NcutOptions& o = {}) {
    try {
      recursive_ncut(m, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(W), "similarity: NaN at row 4, column 1");
  W = triangles();
  W(1, 4) = 0.5;
  EXPECT_EQ(message(W), "similarity: not symmetric at row 1, column 4");
  W(4, 1) = W(1, 4) = -0.5;
  EXPECT_EQ(message(W), "similarity: negative value at row 1, column 4");
  // Finite, but the degrees and volumes would overflow (a cut value of half the true one came out).
  W = triangles() * 1e307;
  EXPECT_EQ(message(W).rfind("similarity: value ", 0), 0u) << message(W);
  EXPECT_NE(message(W).find("is too large (|v| > 1e+150"), std::string::npos) << message(W);
  EXPECT_EQ(message(Eigen::MatrixXd::Zero(2, 3)), "similarity: must be square, got 2 x 3");
  EXPECT_EQ(message(triangles(), {.beta = 1.5}).rfind("beta:", 0), 0u);
  EXPECT_EQ(message(triangles(), {.alpha = 0.0}).rfind("alpha:", 0), 0u);
}

// Peers: scipy's generalised eigh and scikit-learn's spectral embedding.
TEST(Ncut, EmbeddingAgreesWithScipyAndScikitLearn) {
  if (!test::python_has("sklearn scipy numpy")) GTEST_SKIP() << "python3-sklearn not installed";
  Eigen::MatrixXd W = grouped({0, 2, 3}, 20, 9);
  W.diagonal().setZero();
  const auto n = W.rows();
  std::vector<double> flat(W.data(), W.data() + n * n);
  const std::string out = test::run_python(
      "import numpy as np, scipy.linalg as sl\n"
      "from sklearn.manifold import spectral_embedding\n"
      "W = np.array(" + test::py_list(flat) + ").reshape(" + std::to_string(n) + ", -1)\n"
      "D = np.diag(W.sum(1))\n"
      "lam, X = sl.eigh(D - W, D, subset_by_index=[0, 1])\n"
      "E = spectral_embedding(W, n_components=2, norm_laplacian=True, drop_first=False, random_state=0)\n"
      "print(repr(lam[1]), ' '.join(repr(v) for v in X[:, 1]), ' '.join(repr(v) for v in E[:, 1]))\n");
  const std::vector<double> v = test::parse_doubles(out);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(1 + 2 * n)) << out;
  for (int dl : {1000, 0}) {
    const SecondEigenpair e = second_eigenpair(W, {.dense_limit = dl});
    EXPECT_NEAR(e.lambda, v[0], 1e-9);
    const Eigen::Map<const Eigen::VectorXd> scipy_x(v.data() + 1, n), sk(v.data() + 1 + n, n);
    // Same vector up to sign and scale: |cos| = 1.
    EXPECT_NEAR(std::abs(e.x.normalized().dot(scipy_x.normalized())), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(e.x.normalized().dot(sk.normalized())), 1.0, 1e-6);
  }
}

}  // namespace
}  // namespace grounded::cluster
