#include "nodes/eval/shuffle_baseline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "nodes/eval/information.h"

namespace grounded::eval {
namespace {

const std::vector<int> kA = {1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3};
const std::vector<int> kB = {1, 1, 1, 1, 2, 1, 2, 2, 2, 2, 3, 1, 3, 3, 3, 2, 2};

TEST(ShuffleBaseline, MeanConvergesToExpectedMutualInformation) {
  // reference/algorithms.md §8: EMI 0.1504248026 nats; the mean of 200 000
  // shuffles is 0.15047. 20 000 shuffles: s.e. of the mean ~ 1e-3 nats.
  const ShuffleBaseline b = shuffle_baseline(kA, kB, {.shuffles = 20000, .seed = 3});
  EXPECT_NEAR(b.expected * std::numbers::ln2, 0.1504248026, 1e-9);
  EXPECT_NEAR(b.mean * std::numbers::ln2, 0.1504248026, 3e-3);
  EXPECT_GT(b.sd, 0.0);
  EXPECT_GE(b.p95, b.mean);
  EXPECT_EQ(b.values.size(), 20000u);
}

TEST(ShuffleBaseline, DeterministicForASeedAndDifferentAcrossSeeds) {
  const ShuffleBaseline a = shuffle_baseline(kA, kB, {.shuffles = 100, .seed = 11});
  const ShuffleBaseline b = shuffle_baseline(kA, kB, {.shuffles = 100, .seed = 11});
  const ShuffleBaseline c = shuffle_baseline(kA, kB, {.shuffles = 100, .seed = 12});
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, c.values);
}

TEST(ShuffleBaseline, ShufflingKeepsSizesSoOneClusterGivesZero) {
  const ShuffleBaseline b = shuffle_baseline(kA, std::vector<int>(kA.size(), 0), {.shuffles = 10});
  EXPECT_DOUBLE_EQ(b.mean, 0.0);
  EXPECT_DOUBLE_EQ(b.sd, 0.0);
  EXPECT_DOUBLE_EQ(b.expected, 0.0);
}

TEST(ShuffleBaseline, RejectsZeroShuffles) {
  EXPECT_THROW(shuffle_baseline(kA, kB, {.shuffles = 0}), std::invalid_argument);
}

TEST(MeanSd, SampleStandardDeviation) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  const MeanSd m = mean_sd(v);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7.0), 1e-15);
}

}  // namespace
}  // namespace grounded::eval
