#include "nodes/cluster/consensus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "nodes/eval/information.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

// Strehl & Ghosh's toy example (ClusterPack clusterensemble.m), -1 = NaN.
const std::vector<std::vector<int>> kToy = {
    {1, 1, 1, 2, 2, 3, 3}, {2, 2, 2, 3, 3, 1, 1}, {1, 1, 2, 2, 3, 3, 3}, {1, 2, -1, 1, 2, -1, -1}};
const std::vector<int> kToyConsensus = {0, 0, 0, 1, 1, 2, 2};

TEST(Consensus, ToyExampleAnmiVectors) {
  EXPECT_NEAR(average_nmi(kToyConsensus, kToy), 0.640908888275, 1e-11);
  EXPECT_NEAR(average_nmi(kToyConsensus, kToy, true), 0.717817954868, 1e-11);
}

TEST(Consensus, ToyExampleEveryMethodFindsThePaperConsensus) {
  for (ConsensusMethod m : {ConsensusMethod::cspa, ConsensusMethod::hgpa, ConsensusMethod::mcla}) {
    EXPECT_EQ(consensus_candidate(kToy, m, 3), kToyConsensus) << to_string(m);
  }
  const ConsensusResult r = consensus(kToy, {.k_min = 3, .k_max = 3});
  EXPECT_EQ(r.labels, kToyConsensus);
  EXPECT_NEAR(r.anmi, 0.640908888275, 1e-11);
  EXPECT_EQ(r.k, 3);
  EXPECT_EQ(r.clusters, 3);
}

TEST(Consensus, SupraConsensusKeepsTheHighestAnmi) {
  // Over p = 2..7 (7 objects) a finer labelling beats the paper's 3 clusters:
  // lambda_4 labels only 4 objects, and a refinement of lambda_1 scores
  // sqrt(H1/H) with every input instead of 0 with lambda_4.
  const ConsensusResult r = consensus(kToy);
  EXPECT_EQ(r.candidates.size(), 3u * 6u);
  EXPECT_GT(r.anmi, 0.640908888275);
  for (const ConsensusCandidate& c : r.candidates) {
    EXPECT_LE(c.anmi, r.anmi);
    EXPECT_NEAR(c.anmi, average_nmi(c.labels, kToy), 1e-15);
  }
  EXPECT_NEAR(r.anmi, average_nmi(r.labels, kToy), 1e-15);
}

// r noisy copies of planted labels over n objects: each copy permutes the
// label names and relabels a fraction `noise` of objects at random, and drops
// a fraction `missing`.
std::vector<std::vector<int>> noisy_copies(const std::vector<int>& truth, int k, int r, double noise,
                                           double missing, std::uint64_t seed) {
  eval::Rng rng(seed);
  std::vector<std::vector<int>> out;
  for (int q = 0; q < r; ++q) {
    std::vector<int> names(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) names[i] = 10 * q + i;
    eval::shuffle(std::span<int>(names), rng);
    std::vector<int> l;
    for (int t : truth) {
      int v = names[t];
      if (eval::uniform01(rng) < noise) v = names[eval::uniform_below(rng, static_cast<std::uint64_t>(k))];
      if (eval::uniform01(rng) < missing) v = -1;
      l.push_back(v);
    }
    out.push_back(l);
  }
  return out;
}

std::vector<int> planted(int n, int k) {
  std::vector<int> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[i] = i % k;
  return t;
}

TEST(Consensus, GraphMethodsRecoverPlantedClustersFromNoisyLabellings) {
  // HGPA is left out: with 10 % noise every cluster has pins in every planted
  // group, so every balanced partition cuts every hyperedge (Strehl & Ghosh
  // report HGPA as the weakest of the three for this reason).
  const std::vector<int> truth = planted(600, 5);
  const auto labelings = noisy_copies(truth, 5, 5, 0.10, 0.0, 3);
  for (ConsensusMethod m : {ConsensusMethod::cspa, ConsensusMethod::mcla}) {
    const std::vector<int> c = consensus_candidate(labelings, m, 5);
    EXPECT_GT(eval::nmi(truth, c), 0.97) << to_string(m);
  }
  const ConsensusResult r = consensus(labelings);
  EXPECT_EQ(r.clusters, 5);
  EXPECT_GT(eval::nmi(truth, r.labels), 0.97);
}

TEST(Consensus, EveryMethodRecoversPlantedClustersFromRefinementsWithMissingLabels) {
  // Each labelling splits one planted group in two and misses 15 % of objects.
  const std::vector<int> truth = planted(300, 5);
  eval::Rng rng(6);
  std::vector<std::vector<int>> labelings;
  for (int q = 0; q < 6; ++q) {
    const int split = q % 5;
    std::vector<int> l;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      int v = truth[i] == split && i % 2 == 0 ? 5 : truth[i];
      if (eval::uniform01(rng) < 0.15) v = -1;
      l.push_back(v);
    }
    labelings.push_back(l);
  }
  for (ConsensusMethod m : {ConsensusMethod::cspa, ConsensusMethod::hgpa, ConsensusMethod::mcla}) {
    const std::vector<int> c = consensus_candidate(labelings, m, 5);
    EXPECT_GT(eval::nmi(truth, c), 0.97) << to_string(m);
  }
}

TEST(Consensus, MissingLabelsAreAllowed) {
  // SPEC R5 robustness (b): objects dropped from labellings at random.
  const std::vector<int> truth = planted(200, 2);
  auto labelings = noisy_copies(truth, 2, 12, 0.05, 0.2, 4);
  for (auto& l : labelings) l[7] = -1;  // object 7: no labelling labels it
  const ConsensusResult r = consensus(labelings);
  EXPECT_EQ(r.labels[7], -1);
  std::vector<int> t = truth;
  t[7] = -1;
  EXPECT_DOUBLE_EQ(eval::nmi(t, r.labels), 1.0);
  EXPECT_EQ(r.clusters, 2);
}

TEST(Consensus, SingleLabellingIsReproduced) {
  const std::vector<std::vector<int>> one = {{5, 5, 9, 9, 9, 2}};
  const ConsensusResult r = consensus(one);
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, 1, 1, 1, 2}));
  EXPECT_DOUBLE_EQ(r.anmi, 1.0);
}

TEST(Consensus, KMaxOneGivesOneCluster) {
  const ConsensusResult r = consensus(kToy, {.k_min = 1, .k_max = 1});
  EXPECT_EQ(r.labels, std::vector<int>(7, 0));
  EXPECT_EQ(r.clusters, 1);
}

TEST(Consensus, DeterministicForASeed) {
  const auto labelings = noisy_copies(planted(300, 4), 4, 12, 0.3, 0.1, 9);
  const ConsensusResult a = consensus(labelings, {.seed = 5});
  const ConsensusResult b = consensus(labelings, {.seed = 5});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.anmi, b.anmi);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) EXPECT_EQ(a.candidates[i].labels, b.candidates[i].labels);
}

TEST(Consensus, BadInput) {
  auto message = [](const std::vector<std::vector<int>>& l, const ConsensusOptions& o = {}) {
    try {
      consensus(l, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{0, 1}, {0, 1, 1}}), "labelings: labelling 1 has 3 objects, labelling 0 has 2");
  EXPECT_EQ(message({}), "labelings: need at least one labelling");
  EXPECT_EQ(message(kToy, {.k_min = 0}).rfind("k_min:", 0), 0u);
  EXPECT_EQ(message(kToy, {.k_min = 3, .k_max = 2}).rfind("k_max:", 0), 0u);
  EXPECT_EQ(message(kToy, {.methods = {}}).rfind("methods:", 0), 0u);
  EXPECT_THROW(parse_consensus_method("hmetis"), std::invalid_argument);
  EXPECT_EQ(parse_consensus_method("mcla"), ConsensusMethod::mcla);
}

TEST(Consensus, LabelingsFromMatrix) {
  Eigen::MatrixXd m(3, 2);
  m << 1, std::numeric_limits<double>::quiet_NaN(), 2, -1, 1, 4;
  const auto l = labelings_from_matrix(m);
  EXPECT_EQ(l, (std::vector<std::vector<int>>{{1, 2, 1}, {-1, -1, 4}}));
  m(2, 0) = 1.5;
  try {
    labelings_from_matrix(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at row 2, column 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grounded::cluster
