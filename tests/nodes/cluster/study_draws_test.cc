// The runs of the follow-up studies (study_draws.h): which interactions each run uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "nodes/cluster/study_draws.h"

namespace grounded::cluster {
namespace {

// `trials` interactions of each of `objects` objects, round robin; a similarity is not needed here.
CombinationData combination(const std::string& name, int objects, int trials) {
  CombinationData d;
  d.name = name;
  for (int t = 0; t < trials; ++t)
    for (int o = 0; o < objects; ++o) d.object_of.push_back(o);
  return d;
}

std::map<int, int> per_object(const CombinationData& d, const std::vector<int>& subset) {
  std::map<int, int> n;
  for (int i : subset) ++n[d.object_of[size_t(i)]];
  return n;
}

TEST(StudyDraws, FewestAndMostPerObjectOverEveryCombination) {
  CombinationData short_one = combination("b", 3, 4);
  short_one.object_of.pop_back();  // object 2 has 3
  EXPECT_EQ(fewest_per_object({combination("a", 3, 5), short_one}), 3);
  EXPECT_EQ(most_per_object({combination("a", 3, 5), short_one}), 5);
  EXPECT_EQ(fewest_per_object({}), 0);
  EXPECT_EQ(most_per_object({}), 0);
}

TEST(StudyDraws, ExperienceRunsDrawNOfEachObjectTheSameInEveryCombination) {
  const std::vector<CombinationData> data = {combination("a", 4, 10), combination("b", 4, 10)};
  const RunSubsets runs = experience_runs(data, 3, 5, 42);
  ASSERT_EQ(runs.size(), 5u);
  std::set<std::vector<int>> distinct;
  for (const auto& run : runs) {
    ASSERT_EQ(run.size(), 2u);
    EXPECT_EQ(run[0], run[1]) << "same interactions, same seed: the same trials in every combination";
    EXPECT_TRUE(std::is_sorted(run[0].begin(), run[0].end())) << "recorded order kept";
    for (const auto& [o, n] : per_object(data[0], run[0])) EXPECT_EQ(n, 3) << "object " << o;
    EXPECT_EQ(run[0].size(), 12u);
    distinct.insert(run[0]);
  }
  EXPECT_GT(distinct.size(), 1u) << "repeats draw anew";
  EXPECT_EQ(experience_runs(data, 3, 5, 42), runs) << "seeded";
  EXPECT_NE(experience_runs(data, 3, 5, 43), runs);
  EXPECT_THROW(experience_runs(data, 0, 1, 0), std::invalid_argument);
}

TEST(StudyDraws, AnObjectWithFewerThanNTakesPartWithAllItHas) {
  CombinationData d = combination("a", 3, 6);
  d.object_of.erase(d.object_of.begin() + 2);  // object 2's first trial was skipped: it has 5
  const RunSubsets runs = experience_runs({d}, 6, 3, 9);
  for (const auto& run : runs) {
    EXPECT_EQ(per_object(d, run[0]), (std::map<int, int>{{0, 6}, {1, 6}, {2, 5}}));
    EXPECT_TRUE(std::is_sorted(run[0].begin(), run[0].end()));
  }
  const RunSubsets fewer = experience_runs({d}, 4, 3, 9);
  for (const auto& run : fewer) EXPECT_EQ(per_object(d, run[0]), (std::map<int, int>{{0, 4}, {1, 4}, {2, 4}}));
}

TEST(StudyDraws, OrderRunsArePermutationsOfAllTheData) {
  const std::vector<CombinationData> data = {combination("a", 2, 5)};
  const RunSubsets runs = order_runs(data, 4, 1);
  ASSERT_EQ(runs.size(), 4u);
  std::set<std::vector<int>> distinct;
  for (const auto& run : runs) {
    std::vector<int> sorted = run[0];
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    distinct.insert(run[0]);
  }
  EXPECT_GT(distinct.size(), 1u);
}

TEST(StudyDraws, KeptObjectsAreTheOtherGroupsAndKeepOfOne) {
  const std::vector<int> group = {0, 0, 0, 1, 1, 1, 1, 1, -1};
  const auto kept = draw_kept_objects(group, 1, 2, 20, 7);
  ASSERT_EQ(kept.size(), 20u);
  std::set<std::vector<char>> distinct;
  for (const auto& mask : kept) {
    for (int o : {0, 1, 2, 8}) EXPECT_TRUE(mask[size_t(o)]) << "object " << o << " is not in the thinned group";
    EXPECT_EQ(std::count(mask.begin() + 3, mask.begin() + 8, 1), 2);
    distinct.insert(mask);
  }
  EXPECT_GT(distinct.size(), 3u);
  EXPECT_THROW(draw_kept_objects(group, 1, 6, 1, 0), std::invalid_argument);
  EXPECT_THROW(draw_kept_objects(group, 1, 2, 0, 0), std::invalid_argument);

  const std::vector<CombinationData> data = {combination("a", 9, 2)};
  const RunSubsets runs = kept_object_runs(data, kept);
  for (size_t r = 0; r < runs.size(); ++r) {
    EXPECT_EQ(runs[r][0].size(), 2u * 6u);
    for (int i : runs[r][0]) EXPECT_TRUE(kept[r][size_t(data[0].object_of[size_t(i)])]);
    EXPECT_TRUE(std::is_sorted(runs[r][0].begin(), runs[r][0].end()));
  }
}

TEST(StudyDraws, RemovedObjectsAreOneOfEachGroupPerCombination) {
  const std::vector<int> group = {0, 0, 0, 1, 1, 1, -1};
  const auto removed = draw_removed_objects(group, 3, 10, 5);
  ASSERT_EQ(removed.size(), 10u);
  std::set<std::vector<int>> distinct;
  for (const auto& run : removed) {
    ASSERT_EQ(run.size(), 3u);
    for (const auto& gone : run) {
      ASSERT_EQ(gone.size(), 2u);
      EXPECT_EQ(group[size_t(gone[0])], 0);
      EXPECT_EQ(group[size_t(gone[1])], 1);
      distinct.insert(gone);
    }
  }
  EXPECT_GT(distinct.size(), 3u) << "combinations and repeats draw anew";
  const std::vector<CombinationData> data = {combination("a", 7, 3), combination("b", 7, 3), combination("c", 7, 3)};
  const RunSubsets runs = removed_object_runs(data, removed);
  for (size_t r = 0; r < runs.size(); ++r)
    for (size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(runs[r][c].size(), 3u * 5u);
      for (int i : runs[r][c]) {
        const int o = data[c].object_of[size_t(i)];
        EXPECT_TRUE(o != removed[r][c][0] && o != removed[r][c][1]);
      }
    }
  EXPECT_THROW(removed_object_runs({data[0]}, removed), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::cluster
