#include "nodes/numeric/matrix_checks.h"
#include "tests/error_of.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grounded::numeric {
namespace {

std::string message(const Eigen::MatrixXd& m) {
  return grounded::testing::error_of<std::invalid_argument>([&] { require_usable(m, "points"); });
}

TEST(RequireUsable, PassesFiniteValuesUpToTheBoundAndAnEmptyMatrix) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Ones(3, 4);
  m(1, 2) = -kLargestUsable;
  m(2, 3) = kLargestUsable;
  EXPECT_EQ(message(m), "(no error)");
  EXPECT_EQ(message(Eigen::MatrixXd(0, 4)), "(no error)");
}

TEST(RequireUsable, NamesTheFirstBadEntryInRowOrderAndWhatIsWrongWithIt) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 4);
  m(2, 0) = std::numeric_limits<double>::quiet_NaN();
  m(1, 3) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(m), "points: infinite value at row 1, column 3");
  m(0, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(m), "points: NaN at row 0, column 2");
  m(0, 1) = -1e200;
  EXPECT_EQ(message(m),
            "points: value -1e+200 at row 0, column 1 is too large (|v| > 1e+150: squares and sums would overflow); "
            "rescale the data");
  m(0, 1) = std::nextafter(kLargestUsable, 2 * kLargestUsable);  // the smallest value past the bound
  EXPECT_NE(message(m).find("row 0, column 1 is too large"), std::string::npos) << message(m);
}

}  // namespace
}  // namespace grounded::numeric
