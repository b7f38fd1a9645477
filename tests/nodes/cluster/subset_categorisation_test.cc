// Chapter 5's categorisation re-run on parts of its data (subset_categorisation.h):
// synthetic similarity matrices with two outcome classes whose frequencies differ
// between two groups of objects, as containers and non-containers differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <thread>

#include "nodes/cluster/subset_categorisation.h"
#include "nodes/eval/agreement.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

// n_objects objects x trials interactions, in the thesis's order (trial 1 of every
// object, then trial 2, ...). Objects 0..n/2-1 show outcome 0 in `p_in` of their
// trials, the others in 1 - p_in. Similarity: high within an outcome class, low across,
// with a small seeded jitter so that no two entries tie.
CombinationData synthetic(const std::string& name, int n_objects, int trials, double p_in, std::uint64_t seed,
                          std::vector<int>* outcome_out = nullptr) {
  eval::Rng rng(seed);
  CombinationData d;
  d.name = name;
  std::vector<int> outcome;
  for (int t = 0; t < trials; ++t)
    for (int o = 0; o < n_objects; ++o) {
      d.object_of.push_back(o);
      const double p = o < n_objects / 2 ? p_in : 1.0 - p_in;
      outcome.push_back(eval::uniform01(rng) < p ? 0 : 1);
    }
  const auto n = Eigen::Index(outcome.size());
  d.similarity.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      const double base = outcome[size_t(i)] == outcome[size_t(j)] ? 0.8 : 0.05;
      d.similarity(i, j) = d.similarity(j, i) = i == j ? 1.0 : base + 0.01 * eval::uniform01(rng);
    }
  if (outcome_out) *outcome_out = outcome;
  return d;
}

std::vector<int> iota(size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

const std::vector<int> kGroups = {0, 0, 0, 1, 1, 1};  // objects 0-2 vs 3-5

TEST(CategoriseSubset, SeparatesTheTwoGroupsFromAllTheData) {
  const CombinationData d = synthetic("drop_block/audio", 6, 20, 0.9, 1);
  const Categorisation c = categorise_subset(d, 6, iota(d.object_of.size()), {}, 7);
  EXPECT_EQ(c.outcome_classes, 2);
  ASSERT_EQ(c.labels.size(), 6u);
  // X-means may split a group (k_max 4, 20 trials per object are noisy), never mix them.
  EXPECT_TRUE(eval::misclassified(kGroups, c.labels).items.empty()) << ::testing::PrintToString(c.labels);
  CategoriseOptions two;
  two.k_max = 2;
  EXPECT_TRUE(eval::same_partition(categorise_subset(d, 6, iota(d.object_of.size()), two, 7).labels, kGroups));
}

TEST(CategoriseSubset, AnObjectWithoutInteractionsInTheRunIsUnlabelled) {
  const CombinationData d = synthetic("x", 6, 20, 0.9, 2);
  std::vector<int> subset;
  for (size_t i = 0; i < d.object_of.size(); ++i)
    if (d.object_of[i] != 4) subset.push_back(int(i));
  const Categorisation c = categorise_subset(d, 6, subset, {}, 7);
  EXPECT_EQ(c.labels[4], -1);
  for (int o : {0, 1, 2, 3, 5}) EXPECT_GE(c.labels[size_t(o)], 0) << o;
  EXPECT_TRUE(eval::misclassified(kGroups, c.labels).items.empty()) << ::testing::PrintToString(c.labels);
}

// Taking a subset in some order is the same as building that data set outright:
// the sub-matrix, reordered, with its objects renumbered by first appearance.
TEST(CategoriseSubset, EqualsTheFrameworkOnTheExplicitSubMatrix) {
  const CombinationData d = synthetic("x", 6, 12, 0.7, 3);
  std::vector<int> subset = iota(d.object_of.size());
  eval::Rng rng(5);
  eval::shuffle(std::span<int>(subset), rng);
  subset.resize(50);
  CombinationData explicit_set;
  explicit_set.name = "explicit";
  std::vector<int> object_order;  // explicit object id -> original object
  for (int i : subset) {
    const int o = d.object_of[size_t(i)];
    auto it = std::find(object_order.begin(), object_order.end(), o);
    if (it == object_order.end()) object_order.push_back(o), it = object_order.end() - 1;
    explicit_set.object_of.push_back(int(it - object_order.begin()));
  }
  explicit_set.similarity.resize(50, 50);
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) explicit_set.similarity(a, b) = d.similarity(subset[size_t(a)], subset[size_t(b)]);
  for (std::uint64_t seed : {1ull, 2ull, 3ull}) {
    const Categorisation via_subset = categorise_subset(d, 6, subset, {}, seed);
    const Categorisation direct = categorise_subset(explicit_set, 6, iota(50), {}, seed);
    EXPECT_EQ(via_subset.outcome_classes, direct.outcome_classes);
    for (size_t k = 0; k < object_order.size(); ++k)
      EXPECT_EQ(via_subset.labels[size_t(object_order[k])], direct.labels[k]) << "seed " << seed << " object " << k;
  }
}

TEST(CategoriseSubset, RejectsBadSubsetsNamingTheCombination) {
  const CombinationData d = synthetic("shake/vision", 2, 3, 0.9, 4);
  const auto message = [&](std::vector<int> subset, int n_objects = 2) {
    try {
      categorise_subset(d, n_objects, subset, {}, 0);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("shake/vision: a run needs at least one interaction"), std::string::npos);
  EXPECT_NE(message({0, 6}).find("interaction 6 is outside 0..5"), std::string::npos);
  EXPECT_NE(message({1, 1}).find("interaction 1 is used twice"), std::string::npos);
  EXPECT_NE(message({0, 1}, 1).find("has object 1, outside 0..0"), std::string::npos);
}

TEST(Unify, LeavesOutOneClusterLabellingsAsClusterConsensusDoes) {
  const std::vector<std::vector<int>> splitting = {{0, 0, 0, 1, 1, 1}, {1, 1, 0, 0, 2, 2}};
  std::vector<std::vector<int>> with_constant = splitting;
  with_constant.push_back({0, 0, 0, 0, 0, 0});
  with_constant.push_back({0, 0, -1, 0, 0, 0});
  UnifyOptions o;
  o.consensus.k_max = 4;
  const Unified skipped = unify(with_constant, o);
  const ConsensusResult expected = consensus(splitting, o.consensus);
  EXPECT_EQ(skipped.labels, expected.labels);
  EXPECT_EQ(skipped.k, expected.k);
  EXPECT_DOUBLE_EQ(skipped.anmi, expected.anmi);
  o.skip_single_cluster = false;
  EXPECT_DOUBLE_EQ(unify(with_constant, o).anmi, consensus(with_constant, o.consensus).anmi);
  EXPECT_EQ(splitting_labelings(with_constant), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(splitting_labelings({{0, 0}, {-1, 3}}), (std::vector<std::size_t>{0, 1})) << "none splits: all kept";
}

TEST(RunCategorisations, TheSameOnAnyThreadsAndUnifiesTheCombinations) {
  const std::vector<CombinationData> data = {synthetic("a", 6, 15, 0.9, 11), synthetic("b", 6, 15, 0.8, 12),
                                             synthetic("c", 6, 15, 0.5, 13)};
  const auto full = all_interactions(data);
  std::vector<std::vector<std::vector<int>>> subsets = {full};
  std::vector<std::vector<int>> halves;
  for (const auto& d : data) {
    std::vector<int> h;
    for (size_t i = 0; i < d.object_of.size(); i += 2) h.push_back(int(i));
    halves.push_back(h);
  }
  subsets.push_back(halves);
  StudyOptions options;
  options.seed = 99;
  options.categorise.k_max = 2;
  const auto serial = run_categorisations(data, 6, subsets, options);
  // Jobs run backwards on two threads: results go to their own slots, so nothing changes.
  const ParallelFor threaded = [](std::size_t n, const std::function<void(std::size_t)>& body) {
    std::thread t([&] {
      for (std::size_t i = n; i-- > 0;)
        if (i % 2) body(i);
    });
    for (std::size_t i = n; i-- > 0;)
      if (i % 2 == 0) body(i);
    t.join();
  };
  const auto parallel = run_categorisations(data, 6, subsets, options, threaded);
  ASSERT_EQ(serial.size(), 2u);
  for (size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(serial[r].combinations.size(), 3u);
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(serial[r].combinations[c].labels, parallel[r].combinations[c].labels);
    EXPECT_EQ(serial[r].unified.labels, parallel[r].unified.labels);
  }
  EXPECT_TRUE(eval::same_partition(serial[0].combinations[0].labels, kGroups));
  EXPECT_TRUE(eval::same_partition(serial[0].unified.labels, kGroups))
      << "two of three combinations separate the groups: " << ::testing::PrintToString(serial[0].unified.labels);
  // Combination c's X-means seed is fixed by the study seed: the same run twice is the same.
  EXPECT_EQ(run_categorisations(data, 6, {full}, options)[0].unified.labels, serial[0].unified.labels);
  EXPECT_THROW(run_categorisations(data, 6, {{full[0], full[1]}}, options), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::cluster
