// Hard cluster-ensemble consensus (Strehl & Ghosh 2002, "Cluster ensembles - a
// knowledge reuse framework for combining multiple partitions", JMLR 3), as
// Griffith (2011, §5.2.6) unifies the 12 behaviour-modality categorisations.
//
// Each labelling q contributes its clusters as hyperedges (indicator vectors
// over the n objects). For every p = k_min..k_max and every method:
//   CSPA: co-association graph, edge weight = number of labellings that put
//         both objects in the same cluster (= r * S_ij of the paper, exact
//         integers), partitioned into p parts with METIS;
//   HGPA: the hypergraph itself (vertices = objects, nets = clusters, equal
//         weights as the paper's text says) cut into p balanced parts with
//         hypergraph_partition.h (hMETIS is closed source);
//   MCLA: meta-graph of the clusters with binary Jaccard edge weights (scaled
//         by 10^4 and rounded, METIS needs integers), partitioned into p
//         meta-clusters with METIS; each meta-cluster is collapsed into the MEAN
//         of its indicator vectors and every object goes to the meta-cluster
//         it is most associated with, ties broken by the seeded generator.
// Supra-consensus keeps the candidate with the highest average NMI to the
// inputs, ANMI = (1/r) sum_q NMI(lambda, lambda_q), NMI geometric (eval/information.h),
// each NMI over the objects labelled in lambda_q; ties keep the earlier
// candidate (smaller p, then the order of `methods`).
//
// Missing labels: a negative label means "object not labelled by this
// labelling" (SPEC R5 robustness (b)); such an object is simply absent from that
// labelling's hyperedges. An object that no labelling labels gets -1 in the
// output. Departures: MCLA meta-vertices are unweighted (ClusterPack weights
// them by cluster size); ANMI is unweighted unless weight_anmi_by_labelled
// (ClusterPack's count weighting). Output labels are renumbered 0.. in order of
// first appearance.
// Determinism: METIS and the hypergraph partitioner are seeded from `seed`;
// same inputs + seed = same output. Calls METIS, so run one consensus at a
// time (see graph_partition.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "nodes/cluster/graph_partition.h"
#include "nodes/cluster/hypergraph_partition.h"

namespace grounded::cluster {

enum class ConsensusMethod { cspa, hgpa, mcla };

// "cspa" / "hgpa" / "mcla"; throws std::invalid_argument naming `methods` otherwise.
ConsensusMethod parse_consensus_method(const std::string& name);
const char* to_string(ConsensusMethod m);

struct ConsensusOptions {
  int k_min = 2;   // smallest number of consensus clusters tried (thesis: 2)
  int k_max = 10;  // largest (thesis: 10)
  std::vector<ConsensusMethod> methods = {ConsensusMethod::cspa, ConsensusMethod::hgpa,
                                          ConsensusMethod::mcla};
  std::uint64_t seed = 0;
  MetisScheme metis = MetisScheme::recursive;  // ClusterPack uses pmetis (recursive)
  double hgpa_imbalance = 0.05;                // hMETIS UBfactor 5, as ClusterPack
  bool weight_anmi_by_labelled = false;        // weight each NMI by its labelled-object count
};

struct ConsensusCandidate {
  ConsensusMethod method = ConsensusMethod::cspa;
  int k = 0;                // p requested
  double anmi = 0.0;
  std::vector<int> labels;  // per object, -1 = no labelling labels it
};

struct ConsensusResult {
  std::vector<int> labels;  // the winning candidate's labels
  double anmi = 0.0;
  ConsensusMethod method = ConsensusMethod::cspa;
  int k = 0;                // p of the winner
  int clusters = 0;         // distinct labels in `labels` (may be < k)
  std::vector<ConsensusCandidate> candidates;  // every candidate, in the order tried
};

// labelings: r >= 1 labellings of the same n objects. Throws
// std::invalid_argument naming the labelling whose length differs, or the bad
// parameter (k_min < 1, k_max < k_min, no methods).
ConsensusResult consensus(const std::vector<std::vector<int>>& labelings,
                          const ConsensusOptions& options = {});

// One method at one p (no supra-consensus); same conventions as above.
std::vector<int> consensus_candidate(const std::vector<std::vector<int>>& labelings,
                                     ConsensusMethod method, int k,
                                     const ConsensusOptions& options = {});

// ANMI of `labels` against the labellings (see above).
double average_nmi(const std::vector<int>& labels, const std::vector<std::vector<int>>& labelings,
                   bool weight_by_labelled = false);

// Indices of the labellings that put the items they label into at least two
// clusters; all of them when none does. A one-cluster labelling constrains no
// split, and with NMI(constant, constant) = 1 it rewards a one-cluster
// consensus (cluster.Consensus's skip_single_cluster).
std::vector<std::size_t> splitting_labelings(const std::vector<std::vector<int>>& labelings);

// Whether the labelling puts the items it labels (label >= 0) into at least two clusters.
bool splits_items(const std::vector<int>& labeling);
// Whether any of them does.
bool any_splits(const std::vector<std::vector<int>>& labelings);

// Labellings from an items x labellings matrix, one labelling per column: a NaN
// (empty CSV cell) or negative cell = missing. Throws std::invalid_argument
// "labelings: non-integer value 1.5 at row r, column c" for anything else.
std::vector<std::vector<int>> labelings_from_matrix(const Eigen::MatrixXd& m);

}  // namespace grounded::cluster
