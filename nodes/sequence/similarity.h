// Alignment cost → similarity for spectral clustering (thesis §5.3.3 builds
// the similarity matrix W from Needleman–Wunsch; it does not say how a cost
// becomes a similarity, so this is our choice, documented here).
//
// Both conversions first normalise the cost by the dearest alignment there
// is, all gaps: c̄ = cost / (gap·(|a| + |b|)) ∈ [0, 1] (the optimum never
// exceeds the all-gap alignment). This removes the length bias: two long
// sequences would otherwise look less similar than two short ones with the
// same per-state agreement (the Stoytchev lab's ua_audio_capture divides
// its score by len1 + len2 for the same reason). Then:
//  * kExponential (default): s = exp(−c̄ / σ). A Gaussian-like kernel, the
//    usual input of spectral clustering (von Luxburg 2007): near-identical
//    pairs keep s ≈ 1 and unrelated pairs (c̄ ≈ 0.3–0.5 for random sequences on
//    a 10×10 grid with gap 1) fall to e^−3 … e^−5, which is the contrast Shi &
//    Malik's normalised cut needs to find groups. σ = 0.1 by default.
//  * kLinear: s = 1 − c̄. Parameter-free and bounded, but the off-group
//    similarities stay large (≈ 0.5–0.7), so the graph is nearly complete.
// Both give s ∈ [0, 1] (W ≥ 0, as spectral clustering requires), s = 1 iff
// the cost is 0, and a symmetric matrix from a symmetric cost matrix. Two
// empty sequences have c̄ = 0 (s = 1). Pure functions, double precision.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <string>

namespace grounded::sequence {

enum class SimilarityKind { kExponential, kLinear };

struct SimilarityOptions {
  SimilarityKind kind = SimilarityKind::kExponential;
  double sigma = 0.1;  // σ of kExponential, in units of the normalised cost c̄; > 0
};

SimilarityKind parse_similarity_kind(const std::string& name);  // "exponential" | "linear"

// Throws std::invalid_argument for a negative or non-finite cost, a bad gap,
// or sigma ≤ 0 (kExponential).
double cost_to_similarity(double cost, std::size_t length_a, std::size_t length_b, double gap,
                          const SimilarityOptions& options = {});

// Element-wise on an n × n cost matrix; lengths[i] = |sequence i|. Throws
// naming the offending row and column, or for a lengths/matrix size mismatch.
Eigen::MatrixXd similarity_matrix(const Eigen::MatrixXf& cost, std::span<const std::size_t> lengths, double gap,
                                  const SimilarityOptions& options = {});

}  // namespace grounded::sequence
