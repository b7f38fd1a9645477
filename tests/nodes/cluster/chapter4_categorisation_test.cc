// Chapter 4's categorisation step (thesis §4.2.4: per-object outcome counts, z-scored per class,
// then X-means for 2..3 categories) on two-class counts per 100 pushes: co-movement (f1 > 0.5)
// and the rest. The container counts are those of chapter 4's run at the thesis's 100 pushes
// (docs/reproducing.md, "Chapter 4: why it differs": big red and green buckets 26 and 27, small
// purple and red buckets 10 and 14, bowl 13); the flipped objects' counts decide the result. The
// step keeps the kinds apart, for every seed, while the flipped objects co-move at most about 7
// times in 100, and never does with the run's own flipped counts, where the two big flipped
// buckets co-move 11 and 10 times (the block resting on their flat former bases and riding along,
// or shoved) as often as the small containers. The doc's account of chapter 4 rests on this.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "nodes/cluster/occurrence.h"
#include "nodes/cluster/xmeans.h"

namespace grounded::cluster {
namespace {

const std::vector<double> kContainers = {26, 27, 10, 14, 13};  // big red, big green, small purple, small red, bowl
const std::vector<double> kRunFlipped = {11, 10, 5, 4, 6};     // the same objects flipped

// Categories of the 10 objects (the 5 containers, then the same 5 flipped) for one seed.
std::vector<int> categorise(const std::vector<double>& flipped, std::uint64_t seed) {
  Eigen::MatrixXd counts(10, 2);
  for (int i = 0; i < 5; ++i) {
    counts.row(i) << kContainers[size_t(i)], 100 - kContainers[size_t(i)];
    counts.row(5 + i) << flipped[size_t(i)], 100 - flipped[size_t(i)];
  }
  XMeansOptions o;
  o.k_min = 2;
  o.k_max = 3;
  o.seed = seed;
  return xmeans(zscore_columns(counts), o).labels;
}

// No category holds both a container and a flipped object.
bool kinds_apart(const std::vector<int>& labels) {
  const std::set<int> containers(labels.begin(), labels.begin() + 5);
  for (int i = 5; i < 10; ++i)
    if (containers.count(labels[size_t(i)])) return false;
  return true;
}

TEST(Chapter4Categorisation, KeepsTheKindsApartWhenFlippedObjectsRarelyCoMove) {
  for (const std::vector<double>& flipped :
       {std::vector<double>{0, 0, 0, 0, 0}, {3, 3, 2, 1, 2}, {5, 5, 3, 2, 3}, {7, 6, 4, 3, 4}})
    for (std::uint64_t seed = 0; seed < 20; ++seed)
      EXPECT_TRUE(kinds_apart(categorise(flipped, seed))) << "big flipped red " << flipped[0] << ", seed " << seed;
}

TEST(Chapter4Categorisation, MixesTheKindsWhenTheBigFlippedBucketsCoMoveAsOftenAsTheSmallContainers) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) EXPECT_FALSE(kinds_apart(categorise(kRunFlipped, seed))) << "seed " << seed;
}

}  // namespace
}  // namespace grounded::cluster
