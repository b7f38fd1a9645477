// All-pairs Needleman–Wunsch cost matrix of n state sequences: the hot loop of
// the pipeline (thesis §5.3.3; 2000 sequences of 100–400 states per behaviour
// and modality ≈ 1.25·10¹¹ DP cells).
//
// What a caller may rely on:
//  * Entry (i, j) equals needleman_wunsch_cost(seq_i, seq_j, table, gap) (the
//    float overload) bit for bit, whatever the ISA, thread count or sequence
//    order; the matrix is exactly symmetric with cost(i, i) as its diagonal
//    (0 for the grid and unit tables).
//  * Deterministic: no randomness; threads only change who computes a pair,
//    never how (each pair is computed once, by one lane, with the scalar
//    reference's operation order; there is no reduction across pairs).
//  * The call blocks; it starts `threads` − 1 std::threads and joins them
//    before it returns. The inputs are only read.
//
// How it is fast (see align_kernel_impl.h): sequences are sorted by length
// and cut into groups of W = 4/8/16 targets, one per float lane (SSE2/AVX2/
// AVX-512F chosen at run time with __builtin_cpu_supports); every query runs
// against a group with a per-group substitution profile, the DP tiled into
// column blocks and skewed strips of rows. Only the upper triangle is computed.
// Memory: besides the n × n result, each thread holds one profile of
// 4·W·m·L bytes (m states, L the longest sequence): 2.6 MB for a 10×10 grid
// and L = 400 with AVX-512, 10 MB for 20×20.
#pragma once

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

#include "nodes/sequence/needleman_wunsch.h"
#include "nodes/sequence/substitution.h"

namespace grounded::sequence {

enum class Isa {
  kAuto,    // best the CPU supports: AVX-512F, else AVX2, else SSE2
  kScalar,  // the scalar reference for every pair (slow; for tests)
  kSse2,    // 4 lanes (the baseline; the generic 4-lane path off x86)
  kAvx2,    // 8 lanes
  kAvx512,  // 16 lanes
};

bool isa_supported(Isa isa);  // kAuto and kScalar are always supported
Isa resolve_isa(Isa isa);     // kAuto → the concrete ISA that would run
const char* isa_name(Isa isa);

struct AllPairsOptions {
  float gap = static_cast<float>(kDefaultGap);  // cost of one gap (grid units); see needleman_wunsch.h
  int threads = 1;                              // worker threads, ≥ 1
  Isa isa = Isa::kAuto;                         // throws if the CPU lacks it
};

// n × n costs. Throws std::invalid_argument for a bad gap, threads < 1, an
// unsupported ISA, an invalid or asymmetric table, or a state outside the
// table ("sequences: sequence 4, position 12: state 37 is outside 0..35").
// Empty sequences are allowed (cost to b = gap·|b|, summed gap by gap).
Eigen::MatrixXf all_pairs_cost(std::span<const std::vector<int>> sequences, const SubstitutionTable& table,
                               const AllPairsOptions& options = {});

// Same with the SOM grid table (node id = row·cols + col).
Eigen::MatrixXf all_pairs_cost(std::span<const std::vector<int>> sequences, Grid grid,
                               const AllPairsOptions& options = {});

// Rows and columns `indices` of a computed matrix, in that order (repeats
// allowed): the experience curve's sub-matrix without realigning. Throws
// std::invalid_argument for a non-square matrix or an index outside 0..n−1.
Eigen::MatrixXf submatrix(const Eigen::MatrixXf& matrix, std::span<const int> indices);
Eigen::MatrixXd submatrix(const Eigen::MatrixXd& matrix, std::span<const int> indices);

// Total DP cells of the upper triangle, Σ_{i<j} |a_i|·|a_j| (for GCUPS).
double all_pairs_cells(std::span<const std::vector<int>> sequences);

}  // namespace grounded::sequence
