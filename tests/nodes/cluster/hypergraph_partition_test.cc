#include "nodes/cluster/hypergraph_partition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "nodes/cluster/graph_partition.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

std::vector<int> part_sizes(const std::vector<int>& part, int k) {
  std::vector<int> s(static_cast<std::size_t>(k), 0);
  for (int p : part) ++s[p];
  return s;
}

TEST(HypergraphPartition, TwoGroupsJoinedByOneNet) {
  Hypergraph h;
  h.num_vertices = 8;
  h.nets = {{0, 1, 2}, {1, 2, 3}, {0, 3}, {4, 5, 6}, {5, 6, 7}, {4, 7}, {3, 4}};
  const std::vector<int> part = partition_hypergraph(h, 2);
  EXPECT_EQ(cut_weight(h, part), 1);
  EXPECT_EQ(part_sizes(part, 2), (std::vector<int>{4, 4}));
  EXPECT_EQ(part[0], part[3]);
  EXPECT_NE(part[0], part[4]);
}

// Exhaustive minimum cut over bisections that meet the same balance rule.
long brute_force_bisection(const Hypergraph& h, double imbalance) {
  const int n = h.num_vertices;
  const double t = n / 2.0;
  const long max_side = std::max(static_cast<long>(std::ceil(t)), static_cast<long>((1.0 + imbalance) * t));
  long best = std::numeric_limits<long>::max();
  for (int mask = 0; mask < (1 << n); ++mask) {
    const int ones = __builtin_popcount(static_cast<unsigned>(mask));
    if (ones > max_side || n - ones > max_side) continue;
    std::vector<int> part(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) part[v] = (mask >> v) & 1;
    best = std::min(best, cut_weight(h, part));
  }
  return best;
}

TEST(HypergraphPartition, BisectionMatchesExhaustiveSearch) {
  eval::Rng rng(5);
  for (int trial = 0; trial < 25; ++trial) {
    Hypergraph h;
    h.num_vertices = 12;
    for (int e = 0; e < 14; ++e) {
      std::vector<int> pins;
      for (int v = 0; v < 12; ++v) {
        if (eval::uniform01(rng) < 0.25) pins.push_back(v);
      }
      h.nets.push_back(pins);
      h.net_weights.push_back(1 + static_cast<long>(eval::uniform_below(rng, 3)));
    }
    const std::vector<int> part = partition_hypergraph(h, 2, {.seed = static_cast<std::uint64_t>(trial)});
    EXPECT_EQ(cut_weight(h, part), brute_force_bisection(h, 0.05)) << "trial " << trial;
    const std::vector<int> s = part_sizes(part, 2);
    EXPECT_LE(std::max(s[0], s[1]), 6) << "trial " << trial;
  }
}

TEST(HypergraphPartition, KWayRespectsBalanceAndRecoversPlantedParts) {
  // Five planted groups of 20; nets mostly inside a group, a few across.
  eval::Rng rng(8);
  Hypergraph h;
  h.num_vertices = 100;
  for (int g = 0; g < 5; ++g) {
    for (int e = 0; e < 12; ++e) {
      std::vector<int> pins;
      for (int v = 0; v < 20; ++v) {
        if (eval::uniform01(rng) < 0.5) pins.push_back(g * 20 + v);
      }
      h.nets.push_back(pins);
    }
  }
  for (int e = 0; e < 10; ++e) {
    h.nets.push_back({static_cast<int>(eval::uniform_below(rng, 100)), static_cast<int>(eval::uniform_below(rng, 100))});
  }
  const std::vector<int> part = partition_hypergraph(h, 5);
  for (int s : part_sizes(part, 5)) {
    EXPECT_GE(s, 17);
    EXPECT_LE(s, 23);
  }
  std::vector<int> planted(100);
  for (int v = 0; v < 100; ++v) planted[v] = v / 20;
  EXPECT_LE(cut_weight(h, part), cut_weight(h, planted));
}

TEST(HypergraphPartition, DeterministicAndEdgeCases) {
  Hypergraph h;
  h.num_vertices = 30;
  eval::Rng rng(1);
  for (int e = 0; e < 40; ++e) {
    h.nets.push_back({static_cast<int>(eval::uniform_below(rng, 30)), static_cast<int>(eval::uniform_below(rng, 30)),
                      static_cast<int>(eval::uniform_below(rng, 30))});
    std::sort(h.nets.back().begin(), h.nets.back().end());
    h.nets.back().erase(std::unique(h.nets.back().begin(), h.nets.back().end()), h.nets.back().end());
  }
  EXPECT_EQ(partition_hypergraph(h, 3, {.seed = 4}), partition_hypergraph(h, 3, {.seed = 4}));
  EXPECT_EQ(partition_hypergraph(h, 1), std::vector<int>(30, 0));
  const std::vector<int> singletons = partition_hypergraph(h, 99);
  EXPECT_EQ(part_sizes(singletons, 30), std::vector<int>(30, 1));
  h.nets.push_back({3, 30});
  EXPECT_THROW(partition_hypergraph(h, 2), std::invalid_argument);
}

TEST(GraphPartition, MetisSplitsTwoCliquesAtTheBridge) {
  std::vector<WeightedEdge> edges;
  for (int base : {0, 5}) {
    for (int a = 0; a < 5; ++a) {
      for (int b = a + 1; b < 5; ++b) edges.push_back({base + a, base + b, 10});
    }
  }
  edges.push_back({4, 5, 1});
  for (MetisScheme s : {MetisScheme::recursive, MetisScheme::kway}) {
    const std::vector<int> part = partition_graph(10, edges, 2, s, 1);
    for (int v = 1; v < 5; ++v) EXPECT_EQ(part[v], part[0]);
    for (int v = 6; v < 10; ++v) EXPECT_EQ(part[v], part[5]);
    EXPECT_NE(part[0], part[5]);
    EXPECT_EQ(part, partition_graph(10, edges, 2, s, 1));  // seeded: repeatable
  }
  EXPECT_EQ(partition_graph(10, edges, 1, MetisScheme::recursive, 0), std::vector<int>(10, 0));
  EXPECT_THROW(partition_graph(3, {{0, 0, 1}}, 2, MetisScheme::recursive, 0), std::invalid_argument);
  EXPECT_THROW(partition_graph(3, {{0, 1, 0}}, 2, MetisScheme::recursive, 0), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::cluster
