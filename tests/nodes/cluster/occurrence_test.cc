#include "nodes/cluster/occurrence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace grounded::cluster {
namespace {

// Three objects, outcome classes 0..2; object 2 had one failed trial (-1).
const std::vector<int> kObject = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
const std::vector<int> kOutcome = {0, 0, 1, 2, 1, 1, 1, 1, 2, 2, 0, -1};

TEST(Occurrence, CountsAndProbabilities) {
  Eigen::MatrixXd counts(3, 3), prob(3, 3);
  counts << 2, 1, 1, 0, 4, 0, 1, 0, 2;
  prob << 0.5, 0.25, 0.25, 0, 1, 0, 1.0 / 3, 0, 2.0 / 3;
  EXPECT_TRUE(occurrence(kObject, kOutcome, -1, -1, OccurrenceNorm::counts).isApprox(counts, 0));
  EXPECT_TRUE(occurrence(kObject, kOutcome).isApprox(prob, 1e-15));
}

TEST(Occurrence, ExplicitSizesKeepEmptyRowsAndClasses) {
  const Eigen::MatrixXd h = occurrence(kObject, kOutcome, 4, 5);
  EXPECT_EQ(h.rows(), 4);
  EXPECT_EQ(h.cols(), 5);
  EXPECT_EQ(h.row(3).sum(), 0.0);  // object without interactions: zeros, not NaN
  EXPECT_EQ(h.col(4).sum(), 0.0);
}

TEST(Occurrence, BadInput) {
  EXPECT_THROW(occurrence(std::vector<int>{0, 1}, std::vector<int>{0}), std::invalid_argument);
  try {
    occurrence(std::vector<int>{0, -2}, std::vector<int>{0, 1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at interaction 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(occurrence(std::vector<int>{0, 3}, std::vector<int>{0, 1}, 2, 2), std::invalid_argument);
}

TEST(ZScore, PerColumnSampleStandardDeviation) {
  Eigen::MatrixXd m(4, 2);
  m << 1, 7, 2, 7, 3, 7, 4, 7;
  const Eigen::MatrixXd z = zscore_columns(m);
  const double sd = std::sqrt(5.0 / 3.0);  // of 1, 2, 3, 4 with divisor n - 1
  EXPECT_NEAR(z(0, 0), -1.5 / sd, 1e-15);
  EXPECT_NEAR(z(3, 0), 1.5 / sd, 1e-15);
  EXPECT_EQ(z.col(1), Eigen::VectorXd::Zero(4));  // constant class: zeros
  EXPECT_NEAR(zscore_columns(m, 0)(0, 0), -1.5 / std::sqrt(1.25), 1e-15);
}

TEST(ZScore, DegenerateAndBadInput) {
  EXPECT_EQ(zscore_columns(Eigen::MatrixXd::Ones(1, 3)), Eigen::MatrixXd::Zero(1, 3));  // one row
  EXPECT_EQ(zscore_columns(Eigen::MatrixXd(0, 3)).size(), 0);                            // no rows
  Eigen::MatrixXd m = Eigen::MatrixXd::Ones(3, 2);
  m(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    zscore_columns(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "matrix: NaN at row 2, column 1");
  }
  EXPECT_THROW(zscore_columns(Eigen::MatrixXd::Ones(3, 2), 2), std::invalid_argument);
  m(2, 1) = 1e200;  // finite, but its square is not: the sd would be inf and the column all zeros
  EXPECT_THROW(zscore_columns(m), std::invalid_argument);
  m(2, 1) = 1e150;
  EXPECT_TRUE(zscore_columns(m).allFinite());
  EXPECT_NE(zscore_columns(m)(2, 1), 0.0);
}

}  // namespace
}  // namespace grounded::cluster
