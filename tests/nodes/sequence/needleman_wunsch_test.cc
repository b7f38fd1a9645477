// Needleman–Wunsch with grid-distance substitutions: hand-worked cases and
// the recomputed vectors of reference/algorithms.md §5.2.
#include "nodes/sequence/needleman_wunsch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace grounded::sequence {
namespace {

using V = std::vector<int>;

double nw(const V& a, const V& b, Grid grid, double gap) { return needleman_wunsch_cost(a, b, grid, gap); }

TEST(NeedlemanWunsch, HandWorkedOneByThreeGrid) {
  // Nodes 0, 1, 2 in a row. a = [0, 2], b = [1]: substituting either state by
  // 1 costs 1 and the other state takes a gap; all gaps cost 3·gap.
  EXPECT_DOUBLE_EQ(nw({0, 2}, {1}, {1, 3}, 1.0), 2.0);
  // With gap 0.4, three gaps (1.2) beat 1 + 0.4.
  EXPECT_DOUBLE_EQ(nw({0, 2}, {1}, {1, 3}, 0.4), 1.2);
  // Substitution 0 ↔ 2 costs 2 = two gaps: both alignments tie at 2.
  EXPECT_DOUBLE_EQ(nw({0}, {2}, {1, 3}, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(nw({0}, {2}, {1, 3}, 5.0), 2.0);
}

TEST(NeedlemanWunsch, HandWorkedDiagonalNeighbour) {
  // 2×2 grid: node 0 at (0,0), node 3 at (1,1): distance √2 < 2·gap.
  EXPECT_DOUBLE_EQ(nw({0, 0}, {3, 0}, {2, 2}, 1.0), std::sqrt(2.0));
  // Identical sequences cost nothing; a state against nothing costs one gap.
  EXPECT_DOUBLE_EQ(nw({0, 1, 2, 3}, {0, 1, 2, 3}, {2, 2}, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(nw({0, 1, 2}, {}, {2, 2}, 1.5), 4.5);
  EXPECT_DOUBLE_EQ(nw({}, {}, {2, 2}, 1.5), 0.0);
  // A length difference of one costs at least one gap: [0,1] vs [1] = gap.
  EXPECT_DOUBLE_EQ(nw({0, 1}, {1}, {2, 2}, 1.0), 1.0);
}

TEST(NeedlemanWunsch, ReferenceVectorsThreeByThree) {
  const V a{0, 1, 2, 5, 8, 8, 7}, b{0, 0, 1, 4, 8, 7};
  EXPECT_NEAR(nw(a, b, {3, 3}, 1.0), 4.0, 1e-12);
  EXPECT_NEAR(nw(a, b, {3, 3}, 1.5), 4.5, 1e-12);
  EXPECT_NEAR(nw(a, b, {3, 3}, 2.0), 5.0, 1e-12);
}

TEST(NeedlemanWunsch, ReferenceVectorsFourByFour) {
  const V a{0, 1, 2, 3, 7, 11, 15}, b{0, 4, 8, 12, 13, 14, 15};
  EXPECT_NEAR(nw(a, b, {4, 4}, 0.5), 5.0, 1e-12);
  EXPECT_NEAR(nw(a, b, {4, 4}, 1.0), 8.828427124746190, 1e-12);
  EXPECT_NEAR(nw(a, b, {4, 4}, 2.0), 12.485281374238571, 1e-12);
  EXPECT_NEAR(nw(a, b, {4, 4}, 3.0), 12.727922061357857, 1e-12);
  const V c{0, 5, 10, 15, 14}, d{0, 6, 15};
  EXPECT_NEAR(nw(c, d, {4, 4}, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(nw(c, d, {4, 4}, 1.0), 3.0, 1e-12);
  EXPECT_NEAR(nw(c, d, {4, 4}, 2.0), 5.0, 1e-12);
}

TEST(NeedlemanWunsch, FloatTableAgreesWithDouble) {
  const V a{0, 1, 2, 3, 7, 11, 15}, b{0, 4, 8, 12, 13, 14, 15};
  const SubstitutionTable table = grid_substitution({4, 4});
  EXPECT_NEAR(needleman_wunsch_cost(a, b, table, 1.0f), 8.828427124746190, 1e-5);
  EXPECT_NEAR(needleman_wunsch_cost(a, b, table, 3.0f), 12.727922061357857, 1e-5);
  EXPECT_EQ(needleman_wunsch_cost(a, b, table, 1.0f), needleman_wunsch_cost(b, a, table, 1.0f));
}

TEST(NeedlemanWunsch, GridTableEntries) {
  const SubstitutionTable t = grid_substitution({3, 4});  // node k at (k/4, k%4)
  EXPECT_EQ(t.symbols, 12);
  EXPECT_EQ(t(0, 0), 0.0f);
  EXPECT_EQ(t(0, 3), 3.0f);
  EXPECT_EQ(t(0, 11), std::sqrt(13.0f));  // (0,0) → (2,3)
  EXPECT_EQ(t(5, 6), 1.0f);
  EXPECT_EQ(t(6, 5), 1.0f);
}

TEST(NeedlemanWunsch, RejectsBadInput) {
  const Grid grid{3, 3};
  EXPECT_THROW(nw({0}, {1}, grid, 0.0), std::invalid_argument);
  EXPECT_THROW(nw({0}, {1}, grid, -1.0), std::invalid_argument);
  EXPECT_THROW(nw({0}, {1}, grid, NAN), std::invalid_argument);
  EXPECT_THROW(nw({0}, {1}, {0, 3}, 1.0), std::invalid_argument);
  try {
    nw({0, 1, 9}, {1}, grid, 1.0);
    FAIL() << "state 9 on a 3x3 grid accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a, position 2: state 9 is outside 0..8");
  }
  try {
    nw({0}, {-1}, grid, 1.0);
    FAIL() << "state -1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "b, position 0: state -1 is outside 0..8");
  }
}

TEST(Substitution, CheckTableRejectsAsymmetryAndNegatives) {
  SubstitutionTable t = unit_substitution(3);
  EXPECT_NO_THROW(check_table(t));
  t.cost[1] = 0.5f;
  EXPECT_THROW(check_table(t), std::invalid_argument);
  t = unit_substitution(2);
  t.cost[1] = t.cost[2] = -1.0f;
  EXPECT_THROW(check_table(t), std::invalid_argument);
  t.cost.pop_back();
  EXPECT_THROW(check_table(t), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sequence
