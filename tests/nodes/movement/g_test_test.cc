#include "nodes/movement/g_test.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace grounded::movement {
namespace {

Contingency2x2 table(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
  Contingency2x2 t;
  t.n[0][0] = a;
  t.n[0][1] = b;
  t.n[1][0] = c;
  t.n[1][1] = d;
  return t;
}

struct Vector {
  Contingency2x2 t;
  double g, p;
};

// reference/algorithms.md §7 (scipy chi2_contingency(correction=False,
// lambda_="log-likelihood") and recomputed values).
TEST(GTest, MatchesPublishedValues) {
  const Vector vectors[] = {
      {table(15, 60, 15, 90), 1.01724482057559, 0.313173438083796},
      {table(12, 3, 17, 16), 3.71397874626831, 0.0539586239306732},
      {table(0, 5, 5, 5), 5.23248143764548, 0.0221688832905479},  // zero cell: 0 ln 0 = 0
      {table(0, 10, 10, 0), 27.7258872223978, 1.39779633435815e-07},
      {table(1, 2, 1, 2), 0.0, 1.0},
  };
  for (const Vector& v : vectors) {
    const GTestResult r = g_test(v.t);
    EXPECT_TRUE(r.defined);
    EXPECT_NEAR(r.g, v.g, 1e-12 * std::max(1.0, v.g));
    EXPECT_NEAR(r.p, v.p, 1e-12 * std::max(1e-6, v.p));
  }
  EXPECT_FALSE(dependent(table(15, 60, 15, 90)));
  EXPECT_FALSE(dependent(table(12, 3, 17, 16)));  // p = 0.054 is not < 0.05
  EXPECT_TRUE(dependent(table(12, 3, 17, 16), 0.06));
  EXPECT_TRUE(dependent(table(0, 5, 5, 5)));
}

TEST(GTest, ZeroMarginIsNoEvidence) {
  for (const Contingency2x2& t : {table(45, 0, 0, 0), table(0, 0, 0, 45), table(20, 25, 0, 0), table(0, 0, 0, 0),
                                  table(10, 0, 35, 0)}) {
    const GTestResult r = g_test(t);
    EXPECT_FALSE(r.defined);
    EXPECT_EQ(r.g, 0.0);
    EXPECT_EQ(r.p, 1.0);
    EXPECT_FALSE(dependent(t, 0.999));
  }
}

TEST(GTest, RejectsBadInput) {
  EXPECT_THROW(g_test(table(1, -1, 2, 3)), std::invalid_argument);
  EXPECT_THROW(dependent(table(1, 1, 2, 3), 0.0), std::invalid_argument);
  EXPECT_THROW(dependent(table(1, 1, 2, 3), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::movement
