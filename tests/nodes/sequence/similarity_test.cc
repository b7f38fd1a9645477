#include "nodes/sequence/similarity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace grounded::sequence {
namespace {

TEST(Similarity, ExponentialOfNormalisedCost) {
  // |a| = 7, |b| = 6, gap 1: the all-gap alignment costs 13.
  const double c = 4.0;
  EXPECT_DOUBLE_EQ(cost_to_similarity(c, 7, 6, 1.0), std::exp(-(4.0 / 13.0) / 0.1));
  SimilarityOptions o;
  o.sigma = 0.5;
  EXPECT_DOUBLE_EQ(cost_to_similarity(c, 7, 6, 2.0, o), std::exp(-(4.0 / 26.0) / 0.5));
  EXPECT_DOUBLE_EQ(cost_to_similarity(0.0, 7, 6, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(cost_to_similarity(0.0, 0, 0, 1.0), 1.0);
}

TEST(Similarity, LinearIsOneMinusNormalisedCost) {
  SimilarityOptions o;
  o.kind = SimilarityKind::kLinear;
  EXPECT_DOUBLE_EQ(cost_to_similarity(4.0, 7, 6, 1.0, o), 1.0 - 4.0 / 13.0);
  EXPECT_DOUBLE_EQ(cost_to_similarity(13.0, 7, 6, 1.0, o), 0.0);  // all gaps: the dearest alignment
  EXPECT_EQ(parse_similarity_kind("linear"), SimilarityKind::kLinear);
  EXPECT_EQ(parse_similarity_kind("exponential"), SimilarityKind::kExponential);
  EXPECT_THROW(parse_similarity_kind("gauss"), std::invalid_argument);
}

TEST(Similarity, MatrixIsSymmetricAndBounded) {
  Eigen::MatrixXf cost(3, 3);
  cost << 0, 2, 5, 2, 0, 1, 5, 1, 0;
  const std::vector<std::size_t> lengths{3, 4, 5};
  const Eigen::MatrixXd s = similarity_matrix(cost, lengths, 1.0);
  EXPECT_TRUE(s.isApprox(s.transpose()));
  EXPECT_DOUBLE_EQ(s(0, 2), std::exp(-(5.0 / 8.0) / 0.1));
  EXPECT_DOUBLE_EQ(s(1, 1), 1.0);
  EXPECT_GE(s.minCoeff(), 0.0);
  EXPECT_LE(s.maxCoeff(), 1.0);
}

TEST(Similarity, RejectsBadInput) {
  EXPECT_THROW(cost_to_similarity(-1.0, 2, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(cost_to_similarity(NAN, 2, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(cost_to_similarity(1.0, 2, 2, 0.0), std::invalid_argument);
  SimilarityOptions o;
  o.sigma = 0.0;
  EXPECT_THROW(cost_to_similarity(1.0, 2, 2, 1.0, o), std::invalid_argument);
  Eigen::MatrixXf cost = Eigen::MatrixXf::Zero(2, 2);
  cost(1, 0) = NAN;
  const std::vector<std::size_t> lengths{1, 1};
  try {
    similarity_matrix(cost, lengths, 1.0);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1, column 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(similarity_matrix(Eigen::MatrixXf::Zero(2, 2), std::vector<std::size_t>{1}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sequence
