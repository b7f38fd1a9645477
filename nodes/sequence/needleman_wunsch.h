// Needleman–Wunsch global alignment cost of two state sequences
// (Needleman & Wunsch 1970, J. Mol. Biol. 48:443; thesis §5.3.3).
//
// Minimum total cost over all global alignments of a and b, where aligning
// state x with state y costs substitution(x, y) and every gap (a state of
// one sequence aligned with nothing) costs `gap`:
//   H[0][0] = 0,  H[i][0] = H[i−1][0] + gap,  H[0][j] = H[0][j−1] + gap,
//   H[i][j] = min( min(H[i−1][j−1] + sub(a_i, b_j), H[i−1][j] + gap), H[i][j−1] + gap ),
//   cost = H[|a|][|b|].
// Departures from the paper: we minimise a cost instead of maximising a
// score (the thesis's footnote: equivalently, minimise a weighted edit
// distance), gaps are linear (no separate opening cost: the thesis names
// none), and end gaps cost the same as inner gaps (true global alignment).
//
// Default gap = 1 grid unit (kDefaultGap). Why: one gap then costs as much as
// substituting a state by its grid neighbour. Replacing x by y costs d(x, y),
// deleting x and inserting y costs 2·gap, so with gap = 1 substitutions win
// for states closer than 2 grid units (neighbours and diagonal neighbours)
// and a gap pair wins for states farther apart: the grid geometry decides
// the alignment locally and far-apart states count as unrelated (at most
// 2·gap per pair). A smaller gap (e.g. the Stoytchev lab's 0.5, from
// ua_audio_capture) makes a gap pair no dearer than a neighbour substitution,
// so the alignment degenerates towards a longest-common-subsequence count and
// ignores the grid; a gap above half the grid diameter makes gaps so dear that
// sequences of different lengths are dominated by their length difference.
// gap = 1 is also the value the reference vectors of algorithms.md §5.2 use.
//
// Both functions are pure, thread-safe, and deterministic. The float
// overload is the scalar reference of the all-pairs kernels (all_pairs.h):
// those give its result bit for bit.
#pragma once

#include <span>

#include "nodes/sequence/substitution.h"

namespace grounded::sequence {

inline constexpr double kDefaultGap = 1.0;  // grid units; see above

// Double precision, grid distance computed on the fly. Throws
// std::invalid_argument for a state outside the grid, an invalid grid, or a
// gap that is not finite and > 0.
double needleman_wunsch_cost(std::span<const int> a, std::span<const int> b, Grid grid,
                             double gap = kDefaultGap);

// Float, table-driven: the exact operation order of the all-pairs kernels.
// Throws as above (states checked against table.symbols).
float needleman_wunsch_cost(std::span<const int> a, std::span<const int> b, const SubstitutionTable& table,
                            float gap = static_cast<float>(kDefaultGap));

// Throws std::invalid_argument("gap: must be finite and > 0, got ...").
void check_gap(double gap);

}  // namespace grounded::sequence
