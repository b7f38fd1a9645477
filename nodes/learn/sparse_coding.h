// Sparse coding (Lee, Battle, Raina & Ng 2007, "Efficient sparse coding
// algorithms"), as used in Griffith 2011 §4.2.6: learn n = 2 bases from the
// 30×30 depth images of the training objects, code a novel image against
// them, and label it by its nearest training image in weight space.
//
// Problem (Lee's l1ls_featuresign.m / sparse_coding.m scaling):
//   min_{B,S} ½‖X − B S‖²_F + γ Σ|S_ij|   subject to ‖b_j‖² ≤ c,
// solved by alternating
//  * weights: feature-sign search (Lee et al. Algorithm 1) per input, exact
//    for the L1-regularised least squares ½‖y − B s‖² + γ‖s‖₁;
//  * bases: the Lagrange dual (Lee et al. §3): maximise over λ ≥ 0 the dual
//    of the norm-constrained least squares, then Bᵀ = (SSᵀ + Λ)⁻¹ (XSᵀ)ᵀ.
//    Lee's code hands the dual to MATLAB's fmincon; we use projected Newton
//    with the same gradient and Hessian and a backtracking line search.
// Scale: the problem is not scale-free. Scaling the rows by a scales the codes by a, so the
// least-squares term grows as a² and the L1 term as a·γ: the same γ is a heavy penalty on rows
// of order 1 and none at all on 8-bit images. With γ negligible, a 2-basis fit is a subspace
// whose rotation the L1 term no longer picks, and the codes (and the 1-NN labels) follow the
// seed of the initial bases. GammaScale::DataSd reads γ as Lee's demo does, for rows of unit
// variance (his whitened image patches): the weight applied is γ × the s.d. of the training
// rows' entries, the same codes (up to the factor) as scaling the rows to unit s.d. first.
// Departures: a basis whose weights are all zero is left unchanged by the
// basis step (its dual variable is undefined); the whole data set is one
// batch (Lee's default batch size is 1000, larger than the thesis' data);
// initial bases are random (seeded), centred and normalised like Lee's code.
//
// Layout: rows are samples (one flattened image per row) as elsewhere in
// learn/; bases are m × n with one basis per column (Lee's B); weights are
// samples × n. Deterministic for a given seed; no threads.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace grounded::learn {

// How SparseCodingOptions::gamma is read (see "Scale" above).
enum class GammaScale {
  Absolute,  // γ is the L1 weight in the rows' own units
  DataSd,    // γ is for rows of unit s.d.: the weight applied is γ × the training rows' s.d.
};

struct SparseCodingOptions {
  int bases = 2;            // n, number of basis vectors (thesis: 2)
  double gamma = 0.4;       // γ, L1 weight (Lee's demo: beta 0.4, sigma = noise_var = 1)
  GammaScale gamma_scale = GammaScale::Absolute;
  double basis_norm = 1.0;  // c, bound on each ‖b_j‖² (Lee's VAR_basis)
  int iterations = 100;     // alternations of the weight and basis steps (Lee's num_iters)
  double tolerance = 1e-9;  // stop early when the objective falls by less than this fraction
  std::uint64_t seed = 0;   // initial bases
};

struct SparseCodingModel {
  Eigen::MatrixXd bases;    // m × n, column j = b_j
  Eigen::MatrixXd weights;  // samples × n, the training inputs' codes
  double l1_weight = 0.0;   // the γ applied (options.gamma, times the rows' s.d. for DataSd)
  double objective = 0.0;   // ½‖X − B S‖² + γ‖S‖₁ at the end
  int iterations = 0;       // alternations performed
};

// Feature-sign search: argmin_s ½‖y − A s‖² + γ‖s‖₁ (A is m × n, y has m entries).
// Throws std::invalid_argument on size mismatch, γ < 0 or non-finite input.
Eigen::VectorXd feature_sign_search(const Eigen::MatrixXd& A, const Eigen::VectorXd& y, double gamma,
                                    int max_iterations = 1000);

// Codes of every sample row against fixed bases (m × n): samples × n.
Eigen::MatrixXd sparse_encode(const Eigen::MatrixXd& bases, const Eigen::MatrixXd& samples, double gamma);

// Bases step: argmin_B ‖X − B S‖²_F s.t. ‖b_j‖² ≤ c, via the Lagrange dual.
// X is m × N (inputs as columns), S is n × N, initial is m × n (used for
// unused bases and to start the dual). Returns m × n.
Eigen::MatrixXd learn_bases_dual(const Eigen::MatrixXd& X, const Eigen::MatrixXd& S, double c,
                                 const Eigen::MatrixXd& initial);

// Alternate the two steps on the sample rows.
// Throws std::invalid_argument on empty input, non-finite values or values beyond +-1e150
// (numeric/matrix_checks.h), or bad options.
SparseCodingModel train_sparse_coding(const Eigen::MatrixXd& samples, const SparseCodingOptions& options = {});

// Thesis §4.2.6: code each query against the bases (with the model's l1_weight) and give it
// the label of the training sample with the nearest weights (Euclidean; ties: lower row).
std::vector<int> sparse_coding_classify(const SparseCodingModel& model, std::span<const int> labels,
                                        const Eigen::MatrixXd& queries);

}  // namespace grounded::learn
