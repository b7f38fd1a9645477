// The chapter-4 categorisation path on synthetic histories: outcome classes
// per interaction -> occurrence per object -> z-score per class -> X-means ->
// information gain against container / non-container (Griffith 2011, §4.3).
#include <gtest/gtest.h>

#include <vector>

#include "nodes/cluster/occurrence.h"
#include "nodes/cluster/xmeans.h"
#include "nodes/eval/agreement.h"
#include "nodes/eval/information.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

TEST(Pipeline, ContainersSeparateFromNonContainersByInteractionHistory) {
  // 10 objects x 100 trials; classes 0 = co-movement, 1 = separate, 2 = noise.
  // Containers (0..4) co-move 70 % of the time, non-containers 10 %; noise
  // (the block rolling off) is rarer with containers, 2 % against 10 %.
  eval::Rng rng(12);
  std::vector<int> object, outcome, truth;
  for (int o = 0; o < 10; ++o) {
    truth.push_back(o < 5 ? 0 : 1);
    for (int t = 0; t < 100; ++t) {
      const double u = eval::uniform01(rng);
      const double co = o < 5 ? 0.7 : 0.1;
      object.push_back(o);
      const double noise = o < 5 ? 0.02 : 0.10;
      outcome.push_back(u < co ? 0 : (u < 1.0 - noise ? 1 : 2));
    }
  }
  const Eigen::MatrixXd h = zscore_columns(occurrence(object, outcome, 10, 3, OccurrenceNorm::counts));
  // With 5 objects per category the BIC is far from its asymptotic regime:
  // the corrected Pelleg-Moore BIC splits each category further (k = 4 here),
  // pyclustering's heavier penalty gives k = 3. Every cluster is pure, so the
  // information gain is a full bit either way.
  for (BicVariant v : {BicVariant::pelleg_moore, BicVariant::pyclustering}) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const XMeansResult r = xmeans(h, {.k_max = 5, .bic = v, .seed = seed});
      EXPECT_GE(r.k, 2);
      EXPECT_DOUBLE_EQ(eval::information_gain(truth, r.labels), 1.0);
      EXPECT_TRUE(eval::misclassified(truth, r.labels).items.empty());
    }
  }
  // With k_max = 2 (two categories asked for) the split is exact.
  const XMeansResult two = xmeans(h, {.k_max = 2, .seed = 1});
  EXPECT_EQ(two.k, 2);
  EXPECT_DOUBLE_EQ(eval::nmi(truth, two.labels), 1.0);
}

}  // namespace
}  // namespace grounded::cluster
