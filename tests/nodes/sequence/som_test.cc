#include "nodes/sequence/som.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/error_of.h"

namespace grounded::sequence {
namespace {

// MiniSom's TestMinisom fixture (reference/algorithms.md §4.4): 5x5 map of
// 1-D weights, all 0 except w[2,3] = 5 and w[1,1] = 2.
SomModel minisom_fixture() {
  SomModel m = make_som(5, 5, 1);
  m.weights(0, 2 * 5 + 3) = 5.0;
  m.weights(0, 1 * 5 + 1) = 2.0;
  return m;
}

TEST(Som, MiniSomWinnerAndQuantizationError) {
  const SomModel m = minisom_fixture();
  EXPECT_EQ(best_matching_node(m, Eigen::VectorXd::Constant(1, 5.0)), 13);
  EXPECT_EQ(m.coordinates(13), std::make_pair(2, 3));
  Eigen::MatrixXd a(1, 2), b(1, 2);
  a << 5, 2;
  b << 4, 1;
  EXPECT_EQ(quantization_error(m, a), 0.0);
  EXPECT_EQ(quantization_error(m, b), 1.0);
  EXPECT_EQ(map_columns(m, a), (std::vector<int>{13, 6}));
  // Ties go to the lowest node id.
  EXPECT_EQ(best_matching_node(make_som(3, 3, 2), Eigen::VectorXd::Ones(2)), 0);
}

// One step at t = 0 with MiniSom's defaults (eta 0.5, sigma 1), BMU (1,1).
TEST(Som, OneStepGaussianUpdate) {
  SomModel m = make_som(3, 3, 1);
  m.weights(0, 4) = 1e-12;  // make the centre the unique winner
  EXPECT_EQ(som_update(m, Eigen::VectorXd::Ones(1), 0.5, 1.0), 4);
  for (int k : {0, 2, 6, 8}) EXPECT_NEAR(m.weights(0, k), 0.1839397206, 1e-10) << k;
  for (int k : {1, 3, 5, 7}) EXPECT_NEAR(m.weights(0, k), 0.3032653299, 1e-10) << k;
  EXPECT_NEAR(m.weights(0, 4), 0.5, 1e-10);
}

TEST(Som, AsymptoticSchedule) {
  EXPECT_NEAR(asymptotic_decay(0.5, 250, 1000), 0.333333333333, 1e-9);
  EXPECT_NEAR(asymptotic_decay(1.0, 250, 1000), 0.666666666667, 1e-9);
  EXPECT_NEAR(asymptotic_decay(0.5, 999, 1000), 0.166778, 1e-6);
  EXPECT_NEAR(asymptotic_decay(1.0, 999, 1000), 0.333556, 1e-6);
  EXPECT_DOUBLE_EQ(asymptotic_decay(1.0, 2, 3), 1.0 / (1.0 + 2.0 / 1.5));  // MiniSom test
}

Eigen::MatrixXd clusters(int per_cluster, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double centres[4][2] = {{0, 0}, {0, 10}, {10, 0}, {10, 10}};
  Eigen::MatrixXd x(2, 4 * per_cluster);
  for (int i = 0; i < x.cols(); ++i) {
    x(0, i) = centres[i % 4][0] + noise(rng);
    x(1, i) = centres[i % 4][1] + noise(rng);
  }
  return x;
}

TEST(Som, SeparatesClustersAndIsDeterministic) {
  const Eigen::MatrixXd x = clusters(500, 1);
  SomOptions opt;
  opt.rows = 2;
  opt.cols = 2;
  opt.seed = 42;
  opt.sample_fraction = 0.05;  // 100 of 2000 columns
  opt.epochs = 20;
  const SomModel a = train_som(x, opt);
  const SomModel b = train_som(x, opt);
  EXPECT_TRUE(a.weights == b.weights);  // bit-identical
  const std::vector<int> states = map_columns(a, x);
  std::vector<int> node_of_cluster(4, -1);
  for (int i = 0; i < x.cols(); ++i) {
    if (node_of_cluster[std::size_t(i % 4)] < 0) node_of_cluster[std::size_t(i % 4)] = states[std::size_t(i)];
    EXPECT_EQ(states[std::size_t(i)], node_of_cluster[std::size_t(i % 4)]) << "column " << i;
  }
  std::sort(node_of_cluster.begin(), node_of_cluster.end());
  EXPECT_EQ(node_of_cluster, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_LT(quantization_error(a, x), 1.0);
  opt.seed = 43;
  EXPECT_FALSE(train_som(x, opt).weights == a.weights);
}

// A 1-D manifold on a 1x10 map: neighbouring nodes end up neighbours in input
// space (the weights are monotone along the grid).
TEST(Som, PreservesTopology) {
  Eigen::MatrixXd x(1, 2000);
  for (int i = 0; i < 2000; ++i) x(0, i) = double((i * 7919) % 2000) / 2000.0;
  SomOptions opt;
  opt.rows = 1;
  opt.cols = 10;
  opt.sample_fraction = 0.25;
  opt.epochs = 20;
  const SomModel m = train_som(x, opt);
  const Eigen::RowVectorXd w = m.weights.row(0);
  const double sign = w(9) > w(0) ? 1.0 : -1.0;
  for (int k = 0; k + 1 < 10; ++k) EXPECT_GT(sign * (w(k + 1) - w(k)), 0.0) << w;
  EXPECT_LT(quantization_error(m, x), 0.1);
}

TEST(Som, SeveralSequencesTrainLikeTheirConcatenation) {
  const Eigen::MatrixXd x = clusters(300, 3);
  const std::vector<Eigen::MatrixXd> parts = {x.leftCols(100), x.middleCols(100, 0), x.middleCols(100, 500),
                                              x.rightCols(600)};
  SomOptions opt;
  opt.rows = 3;
  opt.cols = 4;
  opt.seed = 9;
  EXPECT_TRUE(train_som(parts, opt).weights == train_som(x, opt).weights);
}

TEST(Som, RejectsBadInput) {
  Eigen::MatrixXd x = clusters(10, 4);
  SomOptions opt;
  opt.rows = 0;
  EXPECT_THROW(train_som(x, opt), std::invalid_argument);
  opt = {};
  opt.sample_fraction = 0.0;
  EXPECT_THROW(train_som(x, opt), std::invalid_argument);
  EXPECT_THROW(train_som(Eigen::MatrixXd(2, 0)), std::invalid_argument);
  x(1, 17) = NAN;
  const std::string nan = grounded::testing::error_of<std::invalid_argument>([&] { train_som(x); });
  EXPECT_NE(nan.find("row 1, column 17"), std::string::npos) << nan;
  x(1, 17) = 1e200;  // finite, but its squared distance to every node would be inf
  const std::string too_large = grounded::testing::error_of<std::invalid_argument>([&] { train_som(x); });
  EXPECT_NE(too_large.find("value 1e+200 at row 1, column 17 is too large"), std::string::npos) << too_large;
  const SomModel m = make_som(2, 2, 2);
  EXPECT_THROW(map_columns(m, Eigen::MatrixXd::Zero(3, 4)), std::invalid_argument);
  const std::vector<Eigen::MatrixXd> ragged = {Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(3, 3)};
  EXPECT_THROW(train_som(ragged), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sequence
