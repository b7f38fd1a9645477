// Levenshtein edit distance (Levenshtein 1966; thesis §6.3.3 compares
// dependency-graph strings with it, and §5.3.3's footnote names it as the
// unit-cost twin of Needleman–Wunsch): the least number of single-symbol
// insertions, deletions and substitutions that turn a into b.
//
// The all-pairs form reuses the Needleman–Wunsch kernels with the 0/1 table
// and gap 1; float is exact for distances below 2^24, so it returns the
// integer distances exactly. Pure and deterministic, like all_pairs.h.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nodes/sequence/all_pairs.h"

namespace grounded::sequence {

std::size_t levenshtein(std::string_view a, std::string_view b);  // bytes compared as they are
std::size_t levenshtein(std::span<const int> a, std::span<const int> b);

// n × n distances. threads and isa as in AllPairsOptions (its gap is ignored:
// an edit costs 1). Throws std::invalid_argument for threads < 1, an
// unsupported ISA, or a string longer than 2^24 bytes.
Eigen::MatrixXf levenshtein_all_pairs(std::span<const std::string> strings, int threads = 1,
                                      Isa isa = Isa::kAuto);

// The same for integer sequences (e.g. dependency-graph codes 0..7 or SOM
// states); throws std::invalid_argument naming the sequence and position of
// a negative symbol.
Eigen::MatrixXf levenshtein_all_pairs(std::span<const std::vector<int>> sequences, int threads = 1,
                                      Isa isa = Isa::kAuto);

}  // namespace grounded::sequence
