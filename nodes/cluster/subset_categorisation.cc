#include "nodes/cluster/subset_categorisation.h"

#include <stdexcept>

#include "nodes/cluster/occurrence.h"
#include "nodes/cluster/xmeans.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

// The X-means seed of combination c: one draw from a generator seeded by the
// study seed and c, so neighbouring combinations get unrelated streams.
std::uint64_t combination_seed(std::uint64_t seed, std::size_t c) {
  eval::Rng rng(seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(c) + 1)));
  return rng();
}

void check_subset(const CombinationData& data, int n_objects, std::span<const int> subset) {
  const auto n = static_cast<int>(data.object_of.size());
  if (data.similarity.rows() != n || data.similarity.cols() != n) {
    throw std::invalid_argument(data.name + ": similarity is " + std::to_string(data.similarity.rows()) + " x " +
                                std::to_string(data.similarity.cols()) + " for " + std::to_string(n) +
                                " interactions");
  }
  if (subset.empty()) throw std::invalid_argument(data.name + ": a run needs at least one interaction");
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (int i : subset) {
    if (i < 0 || i >= n) {
      throw std::invalid_argument(data.name + ": interaction " + std::to_string(i) + " is outside 0.." +
                                  std::to_string(n - 1));
    }
    if (seen[static_cast<std::size_t>(i)]++) {
      throw std::invalid_argument(data.name + ": interaction " + std::to_string(i) + " is used twice in one run");
    }
    const int o = data.object_of[static_cast<std::size_t>(i)];
    if (o < 0 || o >= n_objects) {
      throw std::invalid_argument(data.name + ": interaction " + std::to_string(i) + " has object " +
                                  std::to_string(o) + ", outside 0.." + std::to_string(n_objects - 1));
    }
  }
}

}  // namespace

Categorisation categorise_subset(const CombinationData& data, int n_objects, std::span<const int> subset,
                                 const CategoriseOptions& options, std::uint64_t xmeans_seed) {
  check_subset(data, n_objects, subset);
  const std::vector<int> rows(subset.begin(), subset.end());
  const Eigen::MatrixXd w = data.similarity(rows, rows);
  const NcutResult outcomes = recursive_ncut(w, options.ncut);

  // Occurrence rows in order of the objects' first appearance in this run.
  std::vector<int> row_of_object(static_cast<std::size_t>(n_objects), -1), object_of_row, local_object;
  for (int i : subset) {
    const int o = data.object_of[static_cast<std::size_t>(i)];
    int& row = row_of_object[static_cast<std::size_t>(o)];
    if (row < 0) {
      row = static_cast<int>(object_of_row.size());
      object_of_row.push_back(o);
    }
    local_object.push_back(row);
  }
  const Eigen::MatrixXd e = occurrence(local_object, outcomes.labels, static_cast<int>(object_of_row.size()),
                                       outcomes.k, OccurrenceNorm::probability);
  XMeansOptions xo;
  xo.k_min = options.k_min;
  xo.k_max = options.k_max;
  xo.bic = options.bic;
  xo.seed = xmeans_seed;
  const XMeansResult categories = xmeans(e, xo);

  Categorisation out;
  out.outcome_classes = outcomes.k;
  out.labels.assign(static_cast<std::size_t>(n_objects), -1);
  for (std::size_t r = 0; r < object_of_row.size(); ++r) {
    out.labels[static_cast<std::size_t>(object_of_row[r])] = categories.labels[r];
  }
  return out;
}

Unified unify(const std::vector<std::vector<int>>& labelings, const UnifyOptions& options) {
  std::vector<std::vector<int>> used;
  if (options.skip_single_cluster) {
    for (std::size_t q : splitting_labelings(labelings)) used.push_back(labelings[q]);
  } else {
    used = labelings;
  }
  const ConsensusResult r = consensus(used, options.consensus);
  return {r.labels, r.method, r.k, r.anmi};
}

std::vector<StudyRun> run_categorisations(const std::vector<CombinationData>& data, int n_objects,
                                          const std::vector<std::vector<std::vector<int>>>& subsets,
                                          const StudyOptions& options, const ParallelFor& parallel) {
  const std::size_t combinations = data.size();
  for (std::size_t r = 0; r < subsets.size(); ++r) {
    if (subsets[r].size() != combinations) {
      throw std::invalid_argument("subsets: run " + std::to_string(r) + " has " + std::to_string(subsets[r].size()) +
                                  " subsets for " + std::to_string(combinations) + " combinations");
    }
    for (std::size_t c = 0; c < combinations; ++c) check_subset(data[c], n_objects, subsets[r][c]);
  }
  std::vector<std::uint64_t> seeds;
  for (std::size_t c = 0; c < combinations; ++c) seeds.push_back(combination_seed(options.seed, c));

  std::vector<StudyRun> runs(subsets.size());
  for (auto& run : runs) run.combinations.resize(combinations);
  // Validated above, so a job can only fail inside an algorithm; keep the
  // first such error (by job index, not by time) and rethrow it here.
  std::vector<std::string> errors(subsets.size() * combinations);
  parallel(errors.size(), [&](std::size_t job) {
    const std::size_t r = job / combinations, c = job % combinations;
    try {
      runs[r].combinations[c] = categorise_subset(data[c], n_objects, subsets[r][c], options.categorise, seeds[c]);
    } catch (const std::invalid_argument& e) {
      errors[job] = e.what();
    }
  });
  for (const auto& e : errors) {
    if (!e.empty()) throw std::invalid_argument(e);
  }
  for (auto& run : runs) {
    std::vector<std::vector<int>> labelings;
    for (const auto& c : run.combinations) labelings.push_back(c.labels);
    run.unified = unify(labelings, options.unify);
  }
  return runs;
}

std::vector<std::vector<int>> all_interactions(const std::vector<CombinationData>& data) {
  std::vector<std::vector<int>> out;
  for (const auto& d : data) {
    std::vector<int> all(d.object_of.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    out.push_back(std::move(all));
  }
  return out;
}

}  // namespace grounded::cluster
