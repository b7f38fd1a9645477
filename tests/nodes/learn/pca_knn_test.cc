#include "nodes/learn/knn.h"
#include "nodes/learn/pca.h"
#include "python_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/error_of.h"

namespace grounded::learn {
namespace {

using testing::run_python;
using testing::sklearn_available;
using testing::write_matrix;

// 20 "images" of 30 features with a few strong directions, like the thesis' crops.
Eigen::MatrixXd data(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd latent(n, 4), mix(4, d), x(n, d);
  for (Eigen::Index i = 0; i < latent.size(); ++i) latent.data()[i] = g(rng) * (1.0 + double(i / n) * 2.0);
  for (Eigen::Index i = 0; i < mix.size(); ++i) mix.data()[i] = g(rng);
  x = latent * mix;
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += 0.3 * g(rng) + 5.0;
  return x;
}

TEST(Pca, HandWorked) {
  Eigen::MatrixXd x(4, 2);
  x << -1, -1, 1, 1, -2, -2, 2, 2;  // all variance along (1,1)/sqrt 2
  const PcaModel m = fit_pca(x);
  ASSERT_EQ(m.components.cols(), 2);
  EXPECT_NEAR(m.explained_variance(0), 10.0 / 3.0 * 2.0 / 2.0 * 2.0, 1e-12);  // sum of squares 20 over n-1 = 3
  EXPECT_NEAR(m.explained_variance_ratio(0), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(m.components(0, 0)), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(fit_pca(x, {0, 0.5}).components.cols(), 1);
  const Eigen::MatrixXd z = pca_transform(m, x);
  EXPECT_NEAR(std::abs(z(3, 0)), 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(Pca, MatchesScikitLearn) {
  if (!sklearn_available()) GTEST_SKIP() << "python3-sklearn is not installed";
  const Eigen::MatrixXd train = data(20, 30, 1), test = data(7, 30, 2);
  const std::string a = write_matrix(train, "pca_train"), b = write_matrix(test, "pca_test");
  const std::vector<double> out = run_python(
      "import numpy as np\nfrom sklearn.decomposition import PCA\n"
      "X=np.loadtxt('" + a + "',delimiter=','); T=np.loadtxt('" + b + "',delimiter=',')\n"
      "p=PCA(n_components=5, svd_solver='full').fit(X)\n"
      "print(*p.explained_variance_, *p.explained_variance_ratio_, *p.transform(T).ravel())\n"
      "q=PCA(n_components=0.9, svd_solver='full').fit(X); print(q.n_components_)\n");
  ASSERT_EQ(out.size(), 5u + 5u + 35u + 1u) << "python failed";
  const PcaModel m = fit_pca(train, {5, 0.0});
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(m.explained_variance(i), out[std::size_t(i)], 1e-9 * out[std::size_t(i)]);
    EXPECT_NEAR(m.explained_variance_ratio(i), out[std::size_t(5 + i)], 1e-12);
  }
  const Eigen::MatrixXd z = pca_transform(m, test);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(z(r, c), out[std::size_t(10 + r * 5 + c)], 1e-8) << r << "," << c;
  EXPECT_EQ(fit_pca(train, {0, 0.9}).components.cols(), Eigen::Index(out.back()));
}

TEST(Pca, RejectsBadInput) {
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Zero(1, 3)), std::invalid_argument);
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Zero(4, 3), {4, 0.0}), std::invalid_argument);
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Zero(4, 3), {0, 1.5}), std::invalid_argument);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4, 3);
  x(2, 1) = NAN;
  const std::string nan = grounded::testing::error_of<std::invalid_argument>([&] { fit_pca(x); });
  EXPECT_NE(nan.find("row 2, column 1"), std::string::npos) << nan;
  EXPECT_THROW(pca_transform(fit_pca(Eigen::MatrixXd::Identity(4, 3)), Eigen::MatrixXd::Zero(2, 2)),
               std::invalid_argument);
}

TEST(Knn, TieBreaksAreDeterministic) {
  Eigen::MatrixXd train(4, 1);
  train << 0, 2, -2, 4;
  const std::vector<int> labels = {5, 1, 3, 1};
  EXPECT_EQ(nearest_neighbors(train, Eigen::RowVectorXd::Constant(1, 1.0), 3), (std::vector<int>{0, 1, 2}));
  Eigen::MatrixXd q(2, 1);
  q << 1.0, 3.0;
  // q=1: neighbours 0 (label 5), 1 (label 1), then distance tie 2 vs 3 -> row 2 (label 3): 1 vote each -> smallest label 1.
  // q=3: neighbours 1, 3 (both label 1), 0 -> label 1.
  EXPECT_EQ(knn_predict(train, labels, q, 3), (std::vector<int>{1, 1}));
  EXPECT_EQ(knn_predict(train, labels, q, 1), (std::vector<int>{5, 1}));  // tie 0 vs 1 at q=1 -> row 0
}

TEST(Knn, TiedVotesCanGoToTheNearestNeighboursLabel) {
  Eigen::MatrixXd train(4, 1);
  train << 0, 2, -2, 4;
  const std::vector<int> labels = {5, 1, 3, 1};
  Eigen::MatrixXd q(3, 1);
  q << 1.0, 3.0, -1.5;
  // q=1: one vote each for 5 (row 0, nearest), 1 (row 1), 3 (row 2) -> 5, where smallest_label gives 1.
  // q=3: rows 1 and 3 (label 1) and row 0 (label 5): two votes for 1, no tie.
  // q=-1.5: rows 2 (label 3, 0.5 away), 0 (label 5, 1.5), 1 (label 1, 3.5) -> 3; smallest_label gives 1.
  EXPECT_EQ(knn_predict(train, labels, q, 3, KnnTies::nearest), (std::vector<int>{5, 1, 3}));
  EXPECT_EQ(knn_predict(train, labels, q, 3, KnnTies::smallest_label), (std::vector<int>{1, 1, 1}));
  // a two-two tie at k = 4 goes to the label of the nearest neighbour
  const std::vector<int> pairs = {7, 2, 7, 2};
  Eigen::MatrixXd near_zero(1, 1);
  near_zero << 0.1;  // nearest is row 0 (label 7)
  EXPECT_EQ(knn_predict(train, pairs, near_zero, 4, KnnTies::nearest), (std::vector<int>{7}));
  EXPECT_EQ(knn_predict(train, pairs, near_zero, 4, KnnTies::smallest_label), (std::vector<int>{2}));
}

TEST(Knn, MatchesScikitLearn) {
  if (!sklearn_available()) GTEST_SKIP() << "python3-sklearn is not installed";
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd train(60, 5), test(40, 5);
  std::vector<int> labels(60);
  for (int i = 0; i < 60; ++i) {
    labels[std::size_t(i)] = i % 3;
    for (int j = 0; j < 5; ++j) train(i, j) = g(rng) + (j == i % 3 ? 1.5 : 0.0);
  }
  for (Eigen::Index i = 0; i < test.size(); ++i) test.data()[i] = g(rng);
  Eigen::MatrixXd y(60, 1);
  for (int i = 0; i < 60; ++i) y(i, 0) = labels[std::size_t(i)];
  const std::string a = write_matrix(train, "knn_train"), b = write_matrix(test, "knn_test"),
                    c = write_matrix(y, "knn_labels");
  const std::vector<double> out = run_python(
      "import numpy as np\nfrom sklearn.neighbors import KNeighborsClassifier\n"
      "X=np.loadtxt('" + a + "',delimiter=','); T=np.loadtxt('" + b + "',delimiter=','); y=np.loadtxt('" + c +
      "').astype(int)\nprint(*KNeighborsClassifier(3, algorithm='brute').fit(X,y).predict(T))\n");
  ASSERT_EQ(out.size(), 40u) << "python failed";
  const std::vector<int> ours = knn_predict(train, labels, test, 3);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(ours[std::size_t(i)], int(out[std::size_t(i)])) << "query " << i;
}

// A finite value whose square overflows would make the covariance inf and the components NaN
// (explained variance null in results.json, and every projection NaN); it is refused, named.
TEST(Pca, RefusesAValueTooLargeToSquareNamingIt) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Identity(4, 3);
  x(1, 2) = 1e300;
  EXPECT_EQ(grounded::testing::error_of<std::invalid_argument>([&] { fit_pca(x); }),
            "pca: value 1e+300 at row 1, column 2 is too large (|v| > 1e+150: squares and sums would overflow); "
            "rescale the data");
  x(1, 2) = 1e150;
  const PcaModel m = fit_pca(x);
  EXPECT_TRUE(m.components.allFinite());
  EXPECT_TRUE(pca_transform(m, x).allFinite());
}

TEST(Knn, RejectsBadInput) {
  const Eigen::MatrixXd train = Eigen::MatrixXd::Zero(3, 2);
  const std::vector<int> labels = {0, 1, 0};
  EXPECT_THROW(knn_predict(train, labels, Eigen::MatrixXd::Zero(1, 2), 4), std::invalid_argument);
  EXPECT_THROW(knn_predict(train, std::vector<int>{0, 1}, Eigen::MatrixXd::Zero(1, 2), 1), std::invalid_argument);
  EXPECT_THROW(knn_predict(train, labels, Eigen::MatrixXd::Zero(1, 3), 1), std::invalid_argument);
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(2, 2);
  q(1, 0) = INFINITY;
  EXPECT_THROW(knn_predict(train, labels, q, 1), std::invalid_argument);
  q(1, 0) = -1e160;  // its squared distance to every row would be inf: all tied
  EXPECT_THROW(knn_predict(train, labels, q, 1), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::learn
