// Chapter 5's categorisation re-run on part of its data, for the follow-up
// studies of Griffith (2011): the experience curve and order dependence (§5.6)
// and the robustness checks (§5.4.2). The expensive step of §5.3 — aligning
// every pair of interactions — is NOT redone: each run takes the rows and
// columns of a combination's all-pairs similarity matrix that belong to its
// interactions (as the thesis reused its SOMs), then
//   recursive normalised cut (ncut.h)       -> outcome class per interaction
//   occurrence per object (occurrence.h)    -> E_u, a distribution per object
//   X-means (xmeans.h)                      -> the combination's categorisation
// and unifies the combinations' categorisations by consensus (consensus.h).
//
// Order: a run's interactions are processed in the order given, and the
// objects' occurrence rows follow the order in which the objects first appear
// there. X-means seeds its centres by row, so a shuffled order can give
// another categorisation — the order dependence the thesis measured (Fig.
// 5.18). Every random choice inside a run is seeded from the run's options,
// never from the order or the subset, so two runs differ only by their data.
// Determinism: same inputs and options give bit-identical outputs, whatever
// `parallel` does (each run writes only its own slot). Thread-safe except for
// consensus, which calls METIS: run_categorisations calls it from the calling
// thread only.
#pragma once

#include "nodes/data/parallel_for.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "nodes/cluster/bic.h"
#include "nodes/cluster/consensus.h"
#include "nodes/cluster/ncut.h"

namespace grounded::cluster {

// One behaviour-modality combination's data set.
struct CombinationData {
  std::string name;             // e.g. "drop_block/audio"
  Eigen::MatrixXd similarity;   // n x n over its interactions (sequence.Align output)
  std::vector<int> object_of;   // per interaction, its object: an index into the study's object list
};

struct CategoriseOptions {
  NcutOptions ncut = {};  // outcome classes (thesis: alpha 0.995, beta 0.4)
  int k_min = 1;          // X-means bounds on the categories of one combination
  int k_max = 4;
  BicVariant bic = BicVariant::pelleg_moore;
};

struct Categorisation {
  std::vector<int> labels;  // per object of the study (0..k-1); -1 = none of its interactions in the run
  int outcome_classes = 0;  // leaves of the normalised cut
};

// Categorises the objects of `data` from the interactions `subset` (indices
// into data.object_of, in the order to process them; no repeats). n_objects
// is the size of the study's object list. Throws std::invalid_argument for an
// empty subset, an index out of range or repeated, or an object id outside
// [0, n_objects).
Categorisation categorise_subset(const CombinationData& data, int n_objects, std::span<const int> subset,
                                 const CategoriseOptions& options, std::uint64_t xmeans_seed);

struct UnifyOptions {
  ConsensusOptions consensus = {};  // thesis: p = 2..10, CSPA/HGPA/MCLA
  bool skip_single_cluster = true;  // as cluster.Consensus (splitting_labelings)
};

struct Unified {
  std::vector<int> labels;  // per object, -1 = no combination labels it
  ConsensusMethod method = ConsensusMethod::cspa;
  int k = 0;                // p of the winning candidate
  double anmi = 0.0;
};

Unified unify(const std::vector<std::vector<int>>& labelings, const UnifyOptions& options);

struct StudyOptions {
  CategoriseOptions categorise = {};
  UnifyOptions unify = {};
  std::uint64_t seed = 0;  // X-means seed of combination c: derived from (seed, c), the same in every run
};

// One run of the whole framework: every combination categorised from its
// subset, and their consensus.
struct StudyRun {
  std::vector<Categorisation> combinations;  // in the order of `data`
  Unified unified;
};

using grounded::ParallelFor;  // nodes/data/parallel_for.h
using grounded::serial_for;

// subsets[r][c]: the interactions of combination c that run r uses (see
// categorise_subset). The categorisations go through `parallel`; the
// consensus of each run is computed afterwards in the calling thread.
// Throws std::invalid_argument as categorise_subset, or when a run does not
// give one subset per combination.
std::vector<StudyRun> run_categorisations(const std::vector<CombinationData>& data, int n_objects,
                                          const std::vector<std::vector<std::vector<int>>>& subsets,
                                          const StudyOptions& options, const ParallelFor& parallel = serial_for);

// Every interaction of every combination, in recorded order: the full run.
std::vector<std::vector<int>> all_interactions(const std::vector<CombinationData>& data);

}  // namespace grounded::cluster
