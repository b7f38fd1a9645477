#include "nodes/movement/dependency_graphs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace grounded::movement {
namespace {

TEST(DependencyGraphs, PairsAreLexicographic) {
  const auto p = feature_pairs(4);
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(p, expected);
}

// Hand and block move together in frames 0..19, the object never moves.
TEST(DependencyGraphs, HandWorkedWindow) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(50, 3);
  m.block(0, 0, 20, 2).setOnes();
  const DependencyGraphs g = dependency_graphs(m);
  ASSERT_EQ(g.edges.rows(), 6);  // 50 - 45 + 1
  // Window 0 holds [[25, 0], [0, 20]] for hand-block.
  const double G = 2.0 * (25 * std::log(25.0 * 45 / (25 * 25)) + 20 * std::log(20.0 * 45 / (20 * 20)));
  EXPECT_NEAR(g.p_values(0, 0), std::erfc(std::sqrt(G / 2)), 1e-15);
  EXPECT_EQ(g.p_values(0, 1), 1.0);  // object never moves: zero margin
  EXPECT_EQ(g.p_values(0, 2), 1.0);
  for (int w = 0; w < 6; ++w) {
    EXPECT_EQ(g.edges(w, 0), 1);
    EXPECT_EQ(g.edges(w, 1), 0);
    EXPECT_EQ(g.edge_counts[std::size_t(w)], 1);
    EXPECT_EQ(g.codes[std::size_t(w)], 4u);  // first pair is the most significant bit
  }
  EXPECT_EQ(g.string, "444444");
}

TEST(DependencyGraphs, BitOrderFollowsPairOrder) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(45, 3);
  m.block(0, 1, 15, 2).setOnes();  // block and object move together: pair (1,2)
  // The hand moves in 5 of the block's 15 moving frames and 10 of its 30 still
  // ones: exactly independent (G = 0). Moving strictly in turn would be a
  // (negative) dependence and give an edge.
  m.block(0, 0, 5, 1).setOnes();
  m.block(15, 0, 10, 1).setOnes();
  const DependencyGraphs g = dependency_graphs(m);
  ASSERT_EQ(g.codes.size(), 1u);
  EXPECT_EQ(g.codes[0], 1u);
  EXPECT_EQ(g.string, "1");
  m.col(2) = m.col(0);  // now hand-object, pair (0,2)
  EXPECT_EQ(dependency_graphs(m).codes[0], 2u);
}

TEST(DependencyGraphs, AllMovingWindowsHaveNoEdges) {
  const DependencyGraphs g = dependency_graphs(Eigen::MatrixXd::Ones(100, 3));
  ASSERT_EQ(g.codes.size(), 56u);
  for (int c : g.edge_counts) EXPECT_EQ(c, 0);
  EXPECT_EQ(g.string, std::string(56, '0'));
  EXPECT_EQ(dependency_graphs(Eigen::MatrixXd::Zero(44, 3)).codes.size(), 0u);  // shorter than a window
}

// The incremental tables must equal tables recounted from scratch per window.
TEST(DependencyGraphs, IncrementalEqualsRecount) {
  std::mt19937_64 rng(7);
  Eigen::MatrixXd m(300, 4);
  // Slowly varying correlated signals so that both edge states occur.
  for (int c = 0; c < 4; ++c) {
    int state = 0;
    for (int r = 0; r < 300; ++r) {
      if (rng() % 10 == 0) state ^= 1;
      m(r, c) = (c > 0 && rng() % 3 != 0) ? m(r, c - 1) : state;
    }
  }
  DependencyOptions opt;
  opt.window = 30;
  opt.alpha = 0.01;
  const DependencyGraphs g = dependency_graphs(m, opt);
  ASSERT_EQ(g.edges.rows(), 271);
  ASSERT_EQ(g.edges.cols(), 6);
  int edges = 0;
  for (int w = 0; w < 271; ++w) {
    for (int k = 0; k < 6; ++k) {
      Contingency2x2 t;
      for (int r = w; r < w + 30; ++r) ++t.n[int(m(r, g.pairs[std::size_t(k)].first))][int(m(r, g.pairs[std::size_t(k)].second))];
      const GTestResult expected = g_test(t);
      EXPECT_EQ(g.p_values(w, k), expected.p);
      EXPECT_EQ(g.edges(w, k), expected.p < 0.01 ? 1 : 0);
      edges += g.edges(w, k);
    }
  }
  EXPECT_GT(edges, 0);
  EXPECT_LT(edges, 271 * 6);
  EXPECT_EQ(g.string.size(), 271u);
}

TEST(DependencyGraphs, RejectsBadInput) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(50, 3);
  m(7, 2) = 0.5;
  try {
    dependency_graphs(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 7, column 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dependency_graphs(Eigen::MatrixXd::Zero(50, 1)), std::invalid_argument);
  DependencyOptions opt;
  opt.window = 1;
  EXPECT_THROW(dependency_graphs(Eigen::MatrixXd::Zero(50, 3), opt), std::invalid_argument);
  opt = {};
  opt.alpha = 1.5;
  EXPECT_THROW(dependency_graphs(Eigen::MatrixXd::Zero(50, 3), opt), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::movement
