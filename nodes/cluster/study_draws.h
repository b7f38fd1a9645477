// The runs of Griffith's (2011) follow-up studies, as interaction subsets for
// run_categorisations (subset_categorisation.h): subsets[run][combination].
//
//   §5.6 experience: N interactions of every object drawn at random (kept in
//        recorded order), R repeats per N (resample.h's experience_subsamples);
//   §5.6 order dependence: all interactions in R shuffled orders (shuffled_orders);
//   §5.4.2 (a) skewed object set: every object of the other groups and `keep`
//        random objects of one group (thesis: 4 of the 10 non-containers), R repeats;
//   §5.4.2 (b) missing data: for every combination, the interactions of one
//        random object of each group removed, R repeats.
// Groups are what the experimenter knows about the objects (container or not):
// the caller passes them as integer codes per object, so the learning itself
// never sees them. Every combination of a run draws with the same seed, so
// combinations that hold the same interactions get the same draw (the same
// trials, as when the robot's data set is subsampled as a whole).
// Determinism: all draws from eval::Rng (std::mt19937_64) seeded from `seed`.
#pragma once

#include <cstdint>
#include <vector>

#include "nodes/cluster/subset_categorisation.h"

namespace grounded::cluster {

using RunSubsets = std::vector<std::vector<std::vector<int>>>;  // [run][combination] -> interactions

// The fewest / most interactions any object has in any combination (objects
// a combination lacks altogether are not counted); 0 for no data.
int fewest_per_object(const std::vector<CombinationData>& data);
int most_per_object(const std::vector<CombinationData>& data);

// R runs of N interactions per object; an object with fewer than N (a trial
// the session skipped) takes part with all of its interactions. Throws
// std::invalid_argument for N < 1 or repeats < 1.
RunSubsets experience_runs(const std::vector<CombinationData>& data, int per_object, int repeats, std::uint64_t seed);

// R runs over every interaction, each in a shuffled order.
RunSubsets order_runs(const std::vector<CombinationData>& data, int repeats, std::uint64_t seed);

// R draws of the objects to keep: every object whose group is not `group`,
// and `keep` distinct random objects of `group`. Throws std::invalid_argument
// when `group` has fewer than `keep` objects, or keep < 0, repeats < 1.
std::vector<std::vector<char>> draw_kept_objects(const std::vector<int>& group_of, int group, int keep, int repeats,
                                                 std::uint64_t seed);

// The runs that use only the kept objects' interactions (recorded order).
RunSubsets kept_object_runs(const std::vector<CombinationData>& data, const std::vector<std::vector<char>>& kept);

// removed[r][c]: the objects whose interactions combination c loses in run r —
// one random object of every group (groups are the distinct codes >= 0 of
// group_of; objects with a negative code are never removed). Throws
// std::invalid_argument for repeats < 1 or combinations < 1.
std::vector<std::vector<std::vector<int>>> draw_removed_objects(const std::vector<int>& group_of, int combinations,
                                                                int repeats, std::uint64_t seed);

// The runs without the removed objects' interactions (recorded order).
RunSubsets removed_object_runs(const std::vector<CombinationData>& data,
                               const std::vector<std::vector<std::vector<int>>>& removed);

}  // namespace grounded::cluster
