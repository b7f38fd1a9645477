#include "nodes/cluster/study_draws.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "nodes/cluster/resample.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

void require_repeats(int repeats) {
  if (repeats < 1) throw std::invalid_argument("repeats: must be >= 1, got " + std::to_string(repeats));
}

// The interactions of `d` whose object passes `use`, in recorded order.
template <class Use>
std::vector<int> interactions_where(const CombinationData& d, Use use) {
  std::vector<int> out;
  for (std::size_t i = 0; i < d.object_of.size(); ++i) {
    if (use(d.object_of[i])) out.push_back(static_cast<int>(i));
  }
  return out;
}

// Objects of each group, ascending group code then object index.
std::map<int, std::vector<int>> objects_by_group(const std::vector<int>& group_of) {
  std::map<int, std::vector<int>> out;
  for (std::size_t o = 0; o < group_of.size(); ++o) {
    if (group_of[o] >= 0) out[group_of[o]].push_back(static_cast<int>(o));
  }
  return out;
}

std::map<int, int> interactions_per_object(const CombinationData& d) {
  std::map<int, int> count;
  for (int o : d.object_of) ++count[o];
  return count;
}

}  // namespace

int fewest_per_object(const std::vector<CombinationData>& data) {
  int fewest = std::numeric_limits<int>::max();
  bool any = false;
  for (const auto& d : data)
    for (const auto& [o, n] : interactions_per_object(d)) fewest = std::min(fewest, n), any = true;
  return any ? fewest : 0;
}

int most_per_object(const std::vector<CombinationData>& data) {
  int most = 0;
  for (const auto& d : data)
    for (const auto& [o, n] : interactions_per_object(d)) most = std::max(most, n);
  return most;
}

RunSubsets experience_runs(const std::vector<CombinationData>& data, int per_object, int repeats, std::uint64_t seed) {
  require_repeats(repeats);
  if (per_object < 1) throw std::invalid_argument("per_object: must be >= 1, got " + std::to_string(per_object));
  RunSubsets runs(static_cast<std::size_t>(repeats));
  for (const auto& d : data) {
    // The objects that can give N are drawn from; the others keep every interaction.
    const auto count = interactions_per_object(d);
    std::vector<int> drawn_from, drawn_object, always;
    for (std::size_t i = 0; i < d.object_of.size(); ++i) {
      if (count.at(d.object_of[i]) >= per_object) {
        drawn_from.push_back(static_cast<int>(i));
        drawn_object.push_back(d.object_of[i]);
      } else {
        always.push_back(static_cast<int>(i));
      }
    }
    std::vector<std::vector<int>> draws(static_cast<std::size_t>(repeats));
    if (!drawn_from.empty()) draws = experience_subsamples(drawn_object, per_object, repeats, seed);
    for (int r = 0; r < repeats; ++r) {
      std::vector<int> run = always;
      for (int j : draws[static_cast<std::size_t>(r)]) run.push_back(drawn_from[static_cast<std::size_t>(j)]);
      std::sort(run.begin(), run.end());
      runs[static_cast<std::size_t>(r)].push_back(std::move(run));
    }
  }
  return runs;
}

RunSubsets order_runs(const std::vector<CombinationData>& data, int repeats, std::uint64_t seed) {
  require_repeats(repeats);
  RunSubsets runs(static_cast<std::size_t>(repeats));
  for (const auto& d : data) {
    auto orders = shuffled_orders(static_cast<int>(d.object_of.size()), repeats, seed);
    for (int r = 0; r < repeats; ++r) runs[static_cast<std::size_t>(r)].push_back(std::move(orders[r]));
  }
  return runs;
}

std::vector<std::vector<char>> draw_kept_objects(const std::vector<int>& group_of, int group, int keep, int repeats,
                                                 std::uint64_t seed) {
  require_repeats(repeats);
  if (keep < 0) throw std::invalid_argument("keep: must be >= 0, got " + std::to_string(keep));
  std::vector<int> pool;
  for (std::size_t o = 0; o < group_of.size(); ++o) {
    if (group_of[o] == group) pool.push_back(static_cast<int>(o));
  }
  if (static_cast<int>(pool.size()) < keep) {
    throw std::invalid_argument("keep: group " + std::to_string(group) + " has " + std::to_string(pool.size()) +
                                " objects, fewer than " + std::to_string(keep));
  }
  eval::Rng rng(seed);
  std::vector<std::vector<char>> out;
  for (int r = 0; r < repeats; ++r) {
    std::vector<char> kept(group_of.size());
    for (std::size_t o = 0; o < group_of.size(); ++o) kept[o] = group_of[o] != group;
    std::vector<int> draw = pool;
    for (int j = 0; j < keep; ++j) {  // partial Fisher-Yates: the first `keep` are the draw
      const auto k = j + eval::uniform_below(rng, draw.size() - static_cast<std::size_t>(j));
      std::swap(draw[static_cast<std::size_t>(j)], draw[k]);
      kept[static_cast<std::size_t>(draw[static_cast<std::size_t>(j)])] = 1;
    }
    out.push_back(std::move(kept));
  }
  return out;
}

RunSubsets kept_object_runs(const std::vector<CombinationData>& data, const std::vector<std::vector<char>>& kept) {
  RunSubsets runs;
  for (const auto& mask : kept) {
    std::vector<std::vector<int>> run;
    for (const auto& d : data) {
      run.push_back(interactions_where(d, [&](int o) { return o >= 0 && o < int(mask.size()) && mask[o]; }));
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<std::vector<std::vector<int>>> draw_removed_objects(const std::vector<int>& group_of, int combinations,
                                                                int repeats, std::uint64_t seed) {
  require_repeats(repeats);
  if (combinations < 1) {
    throw std::invalid_argument("combinations: must be >= 1, got " + std::to_string(combinations));
  }
  const auto groups = objects_by_group(group_of);
  eval::Rng rng(seed);
  std::vector<std::vector<std::vector<int>>> out(static_cast<std::size_t>(repeats));
  for (auto& run : out) {
    run.resize(static_cast<std::size_t>(combinations));
    for (auto& removed : run) {
      for (const auto& [g, objects] : groups) removed.push_back(objects[eval::uniform_below(rng, objects.size())]);
    }
  }
  return out;
}

RunSubsets removed_object_runs(const std::vector<CombinationData>& data,
                               const std::vector<std::vector<std::vector<int>>>& removed) {
  RunSubsets runs;
  for (std::size_t r = 0; r < removed.size(); ++r) {
    if (removed[r].size() != data.size()) {
      throw std::invalid_argument("removed: run " + std::to_string(r) + " names " + std::to_string(removed[r].size()) +
                                  " combinations, the data has " + std::to_string(data.size()));
    }
    std::vector<std::vector<int>> run;
    for (std::size_t c = 0; c < data.size(); ++c) {
      const auto& gone = removed[r][c];
      run.push_back(interactions_where(data[c], [&](int o) { return std::find(gone.begin(), gone.end(), o) == gone.end(); }));
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace grounded::cluster
