// Internal interface between the all-pairs driver (all_pairs.cc) and its
// SIMD kernels (align_kernel_{sse2,avx2,avx512}.cc). Not for callers.
//
// One job = one query set against one group of W target sequences, one target
// per float lane (inter-sequence parallelism, as in SWIPE, Rognes 2011). Every
// lane runs the recursion of needleman_wunsch.h with the same operations in
// the same order as the scalar float reference, so each lane's result equals
// needleman_wunsch_cost(query, target_k, table, gap) bit for bit; lanes never
// mix, so the grouping cannot change a result.
//
// Buffers are owned by the caller and aligned to 64 bytes.
#pragma once

#include <cstddef>

namespace grounded::sequence::detail {

struct GroupJob {
  int symbols = 0;                  // m
  int width = 0;                    // L: longest target of the group
  const float* profile = nullptr;   // [m][L][W]: sub(s, target_k[j]); 0 past a lane's end
  const int* lane_length = nullptr; // W target lengths, each in 1..L
  const float* gap_run = nullptr;   // gap_run[k] = H[0][k] = H[k][0] (k gaps, summed one by one)
  float gap = 1.0f;
  int block = 0;                    // column block width Bc (profile block kept in L2)
  int batch = 0;                    // queries per block pass Q (their boundary columns kept in L2)
  const int* const* queries = nullptr;
  const int* query_length = nullptr;  // each ≥ 1
  int query_count = 0;
  float* scratch = nullptr;         // scratch_floats(...) floats
  float* out = nullptr;             // query_count × W costs
};

inline std::size_t scratch_floats(int lanes, int block, int batch, int max_query_length) {
  return static_cast<std::size_t>(lanes) *
         (static_cast<std::size_t>(block + 1) + static_cast<std::size_t>(batch) * (max_query_length + 1));
}

void run_group_sse2(const GroupJob& job);    // 4 lanes, baseline x86-64 (and generic vectors elsewhere)
void run_group_avx2(const GroupJob& job);    // 8 lanes
void run_group_avx512(const GroupJob& job);  // 16 lanes

}  // namespace grounded::sequence::detail
