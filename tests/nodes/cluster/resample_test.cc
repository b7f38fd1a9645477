#include "nodes/cluster/resample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace grounded::cluster {
namespace {

// 20 objects x 100 interactions, interleaved as the thesis's trial order.
std::vector<int> thesis_objects() {
  std::vector<int> o;
  for (int t = 0; t < 100; ++t) {
    for (int obj = 0; obj < 20; ++obj) o.push_back(obj);
  }
  return o;
}

TEST(Resample, ExperienceSubsamplesDrawNOfEachObjectWithoutReplacement) {
  const std::vector<int> objects = thesis_objects();
  const auto samples = experience_subsamples(objects, 10, 5, 1);
  ASSERT_EQ(samples.size(), 5u);
  for (const auto& s : samples) {
    EXPECT_EQ(s.size(), 200u);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), s.size());  // no repeats
    std::map<int, int> per;
    for (int i : s) ++per[objects[i]];
    for (int obj = 0; obj < 20; ++obj) EXPECT_EQ(per[obj], 10);
  }
  EXPECT_NE(samples[0], samples[1]);
  // N = all: every interaction once.
  const auto all = experience_subsamples(objects, 100, 1, 1);
  std::vector<int> every(2000);
  std::iota(every.begin(), every.end(), 0);
  EXPECT_EQ(all[0], every);
}

TEST(Resample, DrawsAreUniform) {
  // Object 0 has 4 interactions; drawing 1 of them 8000 times hits each ~2000.
  const std::vector<int> objects = {0, 0, 0, 0};
  std::vector<int> hits(4, 0);
  for (const auto& s : experience_subsamples(objects, 1, 8000, 3)) ++hits[s[0]];
  for (int h : hits) EXPECT_NEAR(h, 2000, 150);
}

TEST(Resample, DeterministicPerSeedAndN) {
  const std::vector<int> objects = thesis_objects();
  EXPECT_EQ(experience_subsamples(objects, 30, 3, 9), experience_subsamples(objects, 30, 3, 9));
  EXPECT_NE(experience_subsamples(objects, 30, 3, 9), experience_subsamples(objects, 30, 3, 10));
}

TEST(Resample, TooFewInteractionsNamesTheObject) {
  std::vector<int> objects = thesis_objects();
  objects.erase(std::find(objects.begin(), objects.end(), 7));  // object 7: 99 interactions
  try {
    experience_subsamples(objects, 100, 1, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "per_object: object 7 has only 99 interactions, fewer than 100");
  }
  EXPECT_THROW(experience_subsamples(objects, 0, 1, 0), std::invalid_argument);
  EXPECT_THROW(experience_subsamples(objects, 5, 0, 0), std::invalid_argument);
}

TEST(Resample, ShuffledOrdersArePermutations) {
  const auto orders = shuffled_orders(50, 4, 2);
  ASSERT_EQ(orders.size(), 4u);
  for (const auto& o : orders) {
    std::vector<int> sorted = o;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expect(50);
    std::iota(expect.begin(), expect.end(), 0);
    EXPECT_EQ(sorted, expect);
  }
  EXPECT_NE(orders[0], orders[1]);
  EXPECT_EQ(shuffled_orders(50, 4, 2), orders);
}

TEST(Resample, ExperienceCurveTable) {
  const std::vector<int> objects = thesis_objects();
  const std::vector<int> ns = {10, 50, 100};
  // Score = fraction of the data used: deterministic, so sd = 0.
  const auto curve = experience_curve(objects, ns, 4, 0, [](const std::vector<int>& s) {
    return static_cast<double>(s.size()) / 2000.0;
  });
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[0].per_object, 10);
  EXPECT_DOUBLE_EQ(curve[0].mean, 0.1);
  EXPECT_DOUBLE_EQ(curve[1].mean, 0.5);
  EXPECT_DOUBLE_EQ(curve[2].mean, 1.0);
  EXPECT_EQ(curve[0].sd, 0.0);
  EXPECT_EQ(curve[0].scores.size(), 4u);
}

}  // namespace
}  // namespace grounded::cluster
