#include "nodes/cluster/resample.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "nodes/eval/rng.h"
#include "nodes/eval/shuffle_baseline.h"

namespace grounded::cluster {
namespace {

void require_repeats(int repeats) {
  if (repeats < 1) throw std::invalid_argument("repeats: must be >= 1, got " + std::to_string(repeats));
}

}  // namespace

std::vector<std::vector<int>> experience_subsamples(std::span<const int> object_of, int per_object,
                                                    int repeats, std::uint64_t seed) {
  require_repeats(repeats);
  if (per_object < 1) {
    throw std::invalid_argument("per_object: must be >= 1, got " + std::to_string(per_object));
  }
  std::vector<std::vector<int>> by_object;
  for (std::size_t i = 0; i < object_of.size(); ++i) {
    const int o = object_of[i];
    if (o < 0) {
      throw std::invalid_argument("object_of: negative object id at interaction " + std::to_string(i));
    }
    if (static_cast<std::size_t>(o) >= by_object.size()) by_object.resize(static_cast<std::size_t>(o) + 1);
    by_object[o].push_back(static_cast<int>(i));
  }
  for (std::size_t o = 0; o < by_object.size(); ++o) {
    if (!by_object[o].empty() && static_cast<int>(by_object[o].size()) < per_object) {
      throw std::invalid_argument("per_object: object " + std::to_string(o) + " has only " +
                                  std::to_string(by_object[o].size()) + " interactions, fewer than " +
                                  std::to_string(per_object));
    }
  }
  eval::Rng rng(seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(per_object));
  std::vector<std::vector<int>> out;
  for (int r = 0; r < repeats; ++r) {
    std::vector<int> pick;
    for (std::vector<int> pool : by_object) {
      // Partial Fisher-Yates: the first per_object entries are the draw.
      const int take = std::min<int>(per_object, static_cast<int>(pool.size()));
      for (int j = 0; j < take; ++j) {
        const auto swap_with = j + eval::uniform_below(rng, pool.size() - static_cast<std::size_t>(j));
        std::swap(pool[j], pool[swap_with]);
      }
      pick.insert(pick.end(), pool.begin(), pool.begin() + take);
    }
    std::sort(pick.begin(), pick.end());
    out.push_back(std::move(pick));
  }
  return out;
}

std::vector<std::vector<int>> shuffled_orders(int n, int repeats, std::uint64_t seed) {
  require_repeats(repeats);
  if (n < 0) throw std::invalid_argument("n: must be >= 0, got " + std::to_string(n));
  eval::Rng rng(seed);
  std::vector<std::vector<int>> out;
  for (int r = 0; r < repeats; ++r) {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    eval::shuffle(std::span<int>(order), rng);
    out.push_back(std::move(order));
  }
  return out;
}

std::vector<CurvePoint> experience_curve(std::span<const int> object_of, std::span<const int> per_object,
                                         int repeats, std::uint64_t seed,
                                         const std::function<double(const std::vector<int>&)>& score) {
  std::vector<CurvePoint> out;
  for (int n : per_object) {
    CurvePoint p;
    p.per_object = n;
    for (const std::vector<int>& sample : experience_subsamples(object_of, n, repeats, seed)) {
      p.scores.push_back(score(sample));
    }
    const eval::MeanSd ms = eval::mean_sd(p.scores);
    p.mean = ms.mean;
    p.sd = ms.sd;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace grounded::cluster
