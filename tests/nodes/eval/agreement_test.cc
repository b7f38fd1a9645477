#include "nodes/eval/agreement.h"

#include <gtest/gtest.h>

#include <vector>

namespace grounded::eval {
namespace {

TEST(Agreement, AdjustedRandIndexHandWorked) {
  // Identical up to renaming -> 1.
  EXPECT_DOUBLE_EQ(adjusted_rand_index(std::vector<int>{0, 0, 1, 1}, std::vector<int>{9, 9, 3, 3}), 1.0);
  // scikit-learn docstring: adjusted_rand_score([0, 0, 1, 2], [0, 0, 1, 1]) = 0.57142857...
  EXPECT_NEAR(adjusted_rand_index(std::vector<int>{0, 0, 1, 2}, std::vector<int>{0, 0, 1, 1}),
              0.5714285714285714, 1e-15);
  // and adjusted_rand_score([0, 0, 1, 1], [0, 1, 0, 1]) = -0.5
  EXPECT_NEAR(adjusted_rand_index(std::vector<int>{0, 0, 1, 1}, std::vector<int>{0, 1, 0, 1}), -0.5,
              1e-15);
  // Both trivial (one cluster each) -> 1 by convention.
  EXPECT_DOUBLE_EQ(adjusted_rand_index(std::vector<int>{1, 1, 1}, std::vector<int>{2, 2, 2}), 1.0);
}

TEST(Agreement, PurityAndMisclassifiedByMajority) {
  // truth: 0 = container, 1 = non-container; cluster 7 holds one non-container.
  const std::vector<int> truth = {0, 0, 0, 1, 1, 1, 1};
  const std::vector<int> clusters = {7, 7, 7, 7, 8, 8, 8};
  EXPECT_NEAR(purity(truth, clusters), 6.0 / 7.0, 1e-15);
  const Misclassified m = misclassified(truth, clusters);
  EXPECT_EQ(m.items, std::vector<int>{3});
  EXPECT_EQ(m.cluster_labels, (std::vector<int>{7, 8}));
  EXPECT_EQ(m.majority, (std::vector<int>{0, 1}));
}

TEST(Agreement, MajorityTieGoesToSmallestTruthLabel) {
  const Misclassified m = misclassified(std::vector<int>{1, 0, -1}, std::vector<int>{4, 4, 4});
  EXPECT_EQ(m.majority, std::vector<int>{0});
  EXPECT_EQ(m.items, std::vector<int>{0});
}

TEST(Agreement, EmptyClusterLabelsDoNotAppear) {
  // Cluster ids need not be contiguous; only the ones used are reported.
  const Misclassified m = misclassified(std::vector<int>{0, 1}, std::vector<int>{0, 5});
  EXPECT_EQ(m.cluster_labels, (std::vector<int>{0, 5}));
  EXPECT_TRUE(m.items.empty());
}

TEST(Agreement, SamePartitionIgnoresNamesAndMissingItems) {
  using V = std::vector<int>;
  EXPECT_TRUE(same_partition(V{0, 0, 1, 1, 2}, V{5, 5, 3, 3, 9}));
  EXPECT_FALSE(same_partition(V{0, 0, 1, 1}, V{0, 0, 0, 0})) << "a merge";
  EXPECT_FALSE(same_partition(V{0, 0, 0, 0}, V{0, 0, 1, 1})) << "a split";
  EXPECT_FALSE(same_partition(V{0, 1, 0, 1}, V{0, 0, 1, 1}));
  // Items either side leaves unlabelled do not count: compared on what both label.
  EXPECT_TRUE(same_partition(V{0, 0, 1, -1}, V{4, 4, 2, 4}));
  EXPECT_TRUE(same_partition(V{-1, -1}, V{0, 1}));
  EXPECT_THROW(same_partition(V{0, 1}, V{0}), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::eval
