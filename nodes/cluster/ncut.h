// Recursive two-way normalised cut (Shi & Malik 2000, "Normalized cuts and
// image segmentation", §2-3), as Griffith (2011, §5.2.4) uses it to find
// outcome classes from a similarity matrix.
//
// For the items of a part: D = diag(W 1); solve (D - W) x = lambda D x
// (spectral.h) for the second smallest lambda; sort the items by x and try
// EVERY threshold between consecutive distinct values (the exact minimum along
// the embedding, Shi & Malik's "l evenly spaced values" taken to the limit),
// keeping the one with the least
//     Ncut(A, B) = cut(A, B) / assoc(A, V) + cut(A, B) / assoc(B, V),
// where V is the part being split. The split is accepted when Ncut < alpha; a
// resulting part is split again only while it holds at least beta * n of the
// INITIAL n items. Leaves are the clusters.
//
// Diagonal: by default W_ii is IGNORED (treated as 0), as scipy and
// scikit-learn do, so self-similarity (NW scores usually put the maximum
// there) neither inflates assoc(A, V) nor changes the Ncut values compared with
// alpha. NcutDiagonal::keep counts it in D and assoc (scikit-image adds a
// self-loop of 1 instead). The test vectors of reference/algorithms.md §2.3
// have W_ii = 0, where both agree.
// Departures: a part whose graph is disconnected is first split into the
// connected component of its lowest-index item and the rest (Ncut = 0, the
// generalised eigenvector is not unique there); Shi & Malik's eigenvector
// stability check is not done (alpha and beta decide).
// Determinism: no randomness; the same W gives the same output bits.
// Thread-safe (no shared state).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nodes/cluster/spectral.h"

namespace grounded::cluster {

enum class NcutDiagonal { ignore, keep };

struct NcutOptions {
  double alpha = 0.995;  // Shi & Malik's Ncut acceptance threshold (thesis: 0.995)
  double beta = 0.40;    // a part is split only if it holds >= beta of the initial items
  NcutDiagonal diagonal = NcutDiagonal::ignore;
  SpectralOptions spectral = {};  // eigen-solver choice and tolerances
};

struct NcutNode {
  std::vector<int> items;  // indices into W, ascending
  int parent = -1;         // index into NcutResult::tree; -1 for the root
  int left = -1;           // child holding items[0] (the lowest index); -1 for a leaf
  int right = -1;
  int label = -1;          // cluster label of a leaf; -1 for an inner node
  bool tried = false;      // whether a split was attempted (false: too small)
  double ncut = 0.0;       // best Ncut found when tried (accepted iff < alpha); DBL_MAX
                           // when the eigenvector is constant (no threshold exists)
  double lambda = 0.0;     // second generalised eigenvalue when tried (0 if disconnected)
};

struct NcutResult {
  std::vector<int> labels;     // per item, 0..k-1, leaves numbered depth-first, left first
  int k = 0;                   // number of leaves
  std::vector<NcutNode> tree;  // tree[0] is the root; parents precede children
};

// W: square, finite, symmetric (to 1e-9 relative), non-negative similarity, no entry beyond
// 1e150 (numeric/matrix_checks.h: the degrees would overflow).
// Throws std::invalid_argument naming the offending row and column, or the
// parameter (alpha <= 0, beta outside [0, 1]).
NcutResult recursive_ncut(const Eigen::MatrixXd& W, const NcutOptions& options = {});

// One level: the best bipartition of the whole of W (diagonal used as given).
struct Bipartition {
  std::vector<int> first;   // positions (0..n-1) in the part with the lowest index
  std::vector<int> second;
  double ncut = 0.0;
  double lambda = 0.0;      // 0 when the graph is disconnected
  Eigen::VectorXd x;        // the generalised eigenvector (empty when disconnected)
};
// W: n >= 2, already validated.
Bipartition best_bipartition(const Eigen::MatrixXd& W, const SpectralOptions& options = {});

}  // namespace grounded::cluster
