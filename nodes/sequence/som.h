// Two-dimensional self-organising map (Kohonen 1982) for turning spectrogram
// or movement columns into state sequences (Griffith 2011 §5.2.3–5.2.4,
// following Sinapov et al. 2009): train one map per behaviour and modality on
// a random 5% of that behaviour's columns, then map every column to its
// best-matching node.
//
// The thesis gives no map size or schedule; the choices here follow MiniSom
// (reference/algorithms.md §4.1) and are documented per field:
//  * rectangular grid, node id = row·cols + col at grid coordinates (row, col)
//    (the same ids the aligner's grid substitution cost uses);
//  * Gaussian neighbourhood h = exp(−dr²/2σ²)·exp(−dc²/2σ²), no cut-off;
//  * online updates w ← w + η(t)·h·(x − w), one training column per step;
//  * asymptotic decay for both η and σ: p(t) = p₀ / (1 + t/(T/2)), t = 0..T−1,
//    T = epochs × training columns, so both end near p₀/3;
//  * weights start at training columns drawn at random (MiniSom's
//    random_weights_init), which suits log-spectra better than unit vectors;
//  * best-matching unit = smallest squared Euclidean distance, lowest node id
//    on ties (MiniSom's C-order argmin).
//
// Randomness: only std::mt19937_64 seeded with options.seed, reduced to a
// range with our own rejection sampler (std::uniform_int_distribution differs
// between standard libraries), so a seed gives bit-identical maps everywhere
// (the build disables FMA contraction). Training is single-threaded by
// design: the online rule is sequential. A SomModel is plain data and may be
// read from many threads at once.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace grounded::sequence {

struct SomOptions {
  int rows = 6;                  // grid rows (6×6: the lab's ROS re-implementation)
  int cols = 6;                  // grid columns
  double sample_fraction = 0.05; // fraction of all input columns drawn (without
                                 // replacement) to train on; thesis: 5%
  int epochs = 10;               // passes over the drawn columns, each in a fresh random order
  double learning_rate = 0.5;    // η₀ (MiniSom default)
  double sigma = 0.0;            // σ₀ in grid units; 0 means max(rows, cols) / 2
  std::uint64_t seed = 0;        // the only source of randomness
};

struct SomModel {
  int rows = 0;
  int cols = 0;
  Eigen::MatrixXd weights;  // dim × (rows·cols); column k = node k's weight vector

  int dim() const { return int(weights.rows()); }
  int nodes() const { return rows * cols; }
  std::pair<int, int> coordinates(int node) const { return {node / cols, node % cols}; }
};

// The decay schedule above: p0 / (1 + t / (T / 2)).
double asymptotic_decay(double p0, double t, double T);

// An all-zero map of the given shape (for tests and hand-built models).
// Throws std::invalid_argument unless rows, cols, dim >= 1.
SomModel make_som(int rows, int cols, int dim);

// One online update with input x, learning rate eta and radius sigma (> 0).
// Returns the best-matching node. Throws on a dimension mismatch.
int som_update(SomModel& model, const Eigen::Ref<const Eigen::VectorXd>& x, double eta, double sigma);

// Train on the columns of `columns` (dim × n).
// Throws std::invalid_argument on an empty input, non-finite values or values
// beyond +-1e150 (naming row and column: numeric/matrix_checks.h), or bad
// options (naming the option).
SomModel train_som(const Eigen::MatrixXd& columns, const SomOptions& options = {});

// Train on the columns of several matrices (e.g. one spectrogram per
// interaction), all with the same number of rows, as if concatenated in order.
SomModel train_som(std::span<const Eigen::MatrixXd> sequences, const SomOptions& options = {});

// Best-matching node of x (ties: lowest id).
int best_matching_node(const SomModel& model, const Eigen::Ref<const Eigen::VectorXd>& x);

// State sequence: the best-matching node of every column, in order.
// Throws std::invalid_argument on a dimension mismatch, non-finite values or
// values beyond +-1e150.
std::vector<int> map_columns(const SomModel& model, const Eigen::MatrixXd& columns);

// Mean Euclidean distance from each column to its best-matching node.
double quantization_error(const SomModel& model, const Eigen::MatrixXd& columns);

}  // namespace grounded::sequence
