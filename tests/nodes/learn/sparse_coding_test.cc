#include "nodes/learn/sparse_coding.h"
#include "python_oracle.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/error_of.h"

namespace grounded::learn {
namespace {

double lasso_objective(const Eigen::MatrixXd& A, const Eigen::VectorXd& y, const Eigen::VectorXd& s, double gamma) {
  return 0.5 * (y - A * s).squaredNorm() + gamma * s.lpNorm<1>();
}

// reference/algorithms.md §9 (converged coordinate descent, KKT checked).
TEST(FeatureSign, PublishedVectors) {
  Eigen::Vector3d y(3, -0.5, 1.2);
  EXPECT_TRUE(feature_sign_search(Eigen::Matrix3d::Identity(), y, 1.0).isApprox(Eigen::Vector3d(2, 0, 0.2), 1e-12));
  Eigen::MatrixXd A(3, 4);
  A << 1, 0, 0.6, 0.2, 0, 1, 0.8, -0.3, 0, 0, 0, 0.9327379053;
  const Eigen::Vector3d x(1, 2, 0.5);
  struct Case {
    double gamma;
    Eigen::Vector4d s;
    double objective;
  };
  const Case cases[] = {{0.5, {0, 0.3888888889, 1.3888888889, 0}, 1.152777777778},
                        {1.0, {0, 0.1111111111, 1.1111111111, 0}, 1.902777777778},
                        {0.1, {0, 0.8345442731, 1.4796798393, 0.3942938153}, 0.285149366213}};
  for (const Case& c : cases) {
    const Eigen::VectorXd s = feature_sign_search(A, x, c.gamma);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(s(i), c.s(i), 1e-9) << "gamma " << c.gamma << ", i " << i;
    EXPECT_NEAR(lasso_objective(A, x, s, c.gamma), c.objective, 1e-9);
  }
  EXPECT_EQ(feature_sign_search(A, x, 100.0), Eigen::VectorXd::Zero(4));  // gamma above max |A^T y|
}

// Random over- and under-complete problems: the KKT conditions hold.
TEST(FeatureSign, SatisfiesOptimalityOnRandomProblems) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 5 + trial % 7, n = 2 + trial % 11;
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd y(m);
    for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = g(rng);
    for (Eigen::Index i = 0; i < y.size(); ++i) y(i) = g(rng);
    const double gamma = 0.05 + 0.3 * (trial % 5);
    const Eigen::VectorXd s = feature_sign_search(A, y, gamma);
    const Eigen::VectorXd grad = A.transpose() * (A * s - y);
    for (int i = 0; i < n; ++i) {
      if (s(i) != 0) EXPECT_NEAR(grad(i), -gamma * (s(i) > 0 ? 1 : -1), 1e-8) << trial;
      else EXPECT_LE(std::abs(grad(i)), gamma + 1e-8) << trial;
    }
  }
}

TEST(FeatureSign, MatchesScikitLearnSparseEncode) {
  if (!testing::sklearn_available()) GTEST_SKIP() << "python3-sklearn is not installed";
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd A(12, 6), X(10, 12);
  for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = g(rng);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = g(rng);
  const std::string a = testing::write_matrix(A, "sc_bases"), x = testing::write_matrix(X, "sc_x");
  const std::vector<double> out = testing::run_python(
      "import numpy as np\nfrom sklearn.decomposition import sparse_encode\n"
      "A=np.loadtxt('" + a + "',delimiter=','); X=np.loadtxt('" + x + "',delimiter=',')\n"
      "print(*sparse_encode(X, A.T, algorithm='lasso_lars', alpha=0.7).ravel())\n");
  ASSERT_EQ(out.size(), 60u) << "python failed";
  const Eigen::MatrixXd s = sparse_encode(A, X, 0.7);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(s(r, c), out[std::size_t(r * 6 + c)], 1e-8) << r << "," << c;
}

TEST(BasesDual, UnconstrainedOptimumWhenFeasible) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd X(6, 30), S(2, 30);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = 0.1 * g(rng);
  for (Eigen::Index i = 0; i < S.size(); ++i) S.data()[i] = 3.0 * g(rng);
  const Eigen::MatrixXd ls = X * S.transpose() * (S * S.transpose()).inverse();
  ASSERT_LT(ls.colwise().squaredNorm().maxCoeff(), 1.0);
  const Eigen::MatrixXd B = learn_bases_dual(X, S, 1.0, Eigen::MatrixXd::Identity(6, 2));
  EXPECT_TRUE(B.isApprox(ls, 1e-8)) << B << "\n\n" << ls;
}

TEST(BasesDual, ConstrainedOptimumBeatsFeasibleAlternatives) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd X(8, 40), S(3, 40);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = 2.0 * g(rng);
  for (Eigen::Index i = 0; i < S.size(); ++i) S.data()[i] = 0.2 * g(rng);
  const Eigen::MatrixXd B = learn_bases_dual(X, S, 1.0, Eigen::MatrixXd::Identity(8, 3));
  const Eigen::VectorXd norms = B.colwise().squaredNorm();
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(norms(j), 1.0, 1e-8);  // the bound is active
  const double best = (X - B * S).squaredNorm();
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixXd P = B;
    for (Eigen::Index i = 0; i < P.size(); ++i) P.data()[i] += 0.05 * g(rng);
    P.colwise().normalize();
    EXPECT_GE((X - P * S).squaredNorm(), best - 1e-9);
  }
  // An unused basis is kept as it was.
  Eigen::MatrixXd S2 = S;
  S2.row(1).setZero();
  const Eigen::MatrixXd init = Eigen::MatrixXd::Identity(8, 3);
  EXPECT_EQ(learn_bases_dual(X, S2, 1.0, init).col(1), init.col(1));
}

// Two families of 30x30 "depth images" (bowl-like and dome-like profiles):
// two bases separate them and 1-NN on the weights labels noisy novel images.
TEST(SparseCoding, LearnsTwoBasesAndClassifiesNovelImages) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> g(0.0, 1.0);
  auto image = [&](int kind, double scale, double noise) {
    Eigen::RowVectorXd v(900);
    for (int r = 0; r < 30; ++r)
      for (int c = 0; c < 30; ++c) {
        const double d = std::hypot(r - 14.5, c - 14.5) / 15.0;
        const double profile = kind == 0 ? (d < 0.8 ? 0.2 + d : 0.0) : (d < 0.8 ? 1.0 - d : 0.0);
        v(r * 30 + c) = scale * profile + noise * g(rng);
      }
    return v;
  };
  Eigen::MatrixXd train(10, 900), test(20, 900);
  std::vector<int> labels(10), truth(20);
  for (int i = 0; i < 10; ++i) {
    train.row(i) = image(i % 2, 0.8 + 0.05 * i, 0.02);
    labels[std::size_t(i)] = i % 2;
  }
  for (int i = 0; i < 20; ++i) {
    test.row(i) = image(i % 2, 0.8 + 0.02 * i, 0.05);  // within the training scales
    truth[std::size_t(i)] = i % 2;
  }
  SparseCodingOptions opt;
  opt.gamma = 0.4;
  const SparseCodingModel model = train_sparse_coding(train, opt);
  EXPECT_EQ(model.bases.rows(), 900);
  EXPECT_EQ(model.bases.cols(), 2);
  EXPECT_EQ(model.weights.rows(), 10);
  for (int j = 0; j < 2; ++j) EXPECT_LE(model.bases.col(j).squaredNorm(), 1.0 + 1e-8);
  EXPECT_EQ(sparse_coding_classify(model, labels, test), truth);
  const SparseCodingModel again = train_sparse_coding(train, opt);
  EXPECT_TRUE(again.bases == model.bases);  // deterministic for a seed
  EXPECT_LT(model.objective, 0.5 * train.squaredNorm());
  // It alternates until the objective stops falling, not once: the first alternation has no
  // previous objective to compare with (an infinite one used to stop every run there).
  EXPECT_GT(model.iterations, 1);
  SparseCodingOptions once = opt;
  once.iterations = 1;
  EXPECT_LT(model.objective, train_sparse_coding(train, once).objective);
}

// GammaScale::DataSd: the same rows in other units (x 255, as 8-bit images of values in [0, 1])
// give the same bases and the codes times 255. Read as absolute, the same gamma is no penalty at
// that scale: the codes lose their zeros.
TEST(SparseCoding, DataSdScaleGivesTheSameCodesInAnyUnits) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd rows(12, 40);
  for (Eigen::Index i = 0; i < rows.size(); ++i) rows.data()[i] = u(rng) < 0.5 ? 0.0 : u(rng);
  SparseCodingOptions o;
  o.bases = 3;
  o.gamma = 0.4;
  o.gamma_scale = GammaScale::DataSd;
  const SparseCodingModel unit = train_sparse_coding(rows, o);
  const SparseCodingModel grey = train_sparse_coding(255.0 * rows, o);
  EXPECT_NEAR(grey.l1_weight, 255.0 * unit.l1_weight, 1e-9 * grey.l1_weight);
  EXPECT_LT((grey.bases - unit.bases).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((grey.weights - 255.0 * unit.weights).cwiseAbs().maxCoeff(),
            1e-6 * 255.0 * unit.weights.cwiseAbs().maxCoeff());
  const auto zeros = [](const Eigen::MatrixXd& w) { return (w.array() == 0.0).count(); };
  EXPECT_GT(zeros(unit.weights), 0);
  EXPECT_EQ(zeros(grey.weights), zeros(unit.weights));
  o.gamma_scale = GammaScale::Absolute;
  EXPECT_LT(zeros(train_sparse_coding(255.0 * rows, o).weights), zeros(unit.weights));
  // Constant rows have s.d. 0: no L1 weight, finite codes.
  const SparseCodingModel flat = train_sparse_coding(Eigen::MatrixXd::Constant(4, 6, 2.0), SparseCodingOptions{
      .bases = 1, .gamma = 0.4, .gamma_scale = GammaScale::DataSd});
  EXPECT_EQ(flat.l1_weight, 0.0);
  EXPECT_TRUE(flat.weights.allFinite());
}

TEST(SparseCoding, RejectsBadInput) {
  EXPECT_THROW(feature_sign_search(Eigen::MatrixXd::Identity(3, 2), Eigen::VectorXd::Zero(2), 0.1),
               std::invalid_argument);
  EXPECT_THROW(feature_sign_search(Eigen::MatrixXd::Identity(3, 2), Eigen::VectorXd::Zero(3), -1.0),
               std::invalid_argument);
  SparseCodingOptions opt;
  opt.bases = 0;
  EXPECT_THROW(train_sparse_coding(Eigen::MatrixXd::Ones(3, 4), opt), std::invalid_argument);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(3, 4);
  x(2, 3) = NAN;
  const std::string nan = grounded::testing::error_of<std::invalid_argument>([&] { train_sparse_coding(x); });
  EXPECT_NE(nan.find("row 2, column 3"), std::string::npos) << nan;
  x(2, 3) = 1e200;  // finite, but its square is not: refused rather than coded as NaN
  const std::string too_large = grounded::testing::error_of<std::invalid_argument>([&] { train_sparse_coding(x); });
  EXPECT_NE(too_large.find("value 1e+200 at row 2, column 3 is too large"), std::string::npos) << too_large;
}

}  // namespace
}  // namespace grounded::learn
