// Movement dependency graphs (Griffith 2011 §6.3.3–6.4.2).
//
// Input: a frames × features matrix of 0/1 movement values (e.g. columns
// hand, block, object). Feature pairs (i, j), i < j, are ordered
// lexicographically: (0,1), (0,2), …, (0,F−1), (1,2), …, (F−2,F−1); for three
// features that is hand–block, hand–object, block–object, as in the thesis.
//
// A window of `window` frames (45 = 3 s at 15 fps) slides one frame at a time;
// window w covers frames [w, w + window), so there are frames − window + 1
// windows (none when frames < window). Each pair's 2×2 table is updated
// incrementally (one frame enters, one leaves). An edge is present iff the
// G-test p-value < alpha (g_test.h: a zero margin never gives an edge). The
// G-test is blind to the sign of association, so two features that move
// strictly in turn are dependent too.
//
// Per window: the edge vector, the edge count, and a code whose binary
// numeral lists the edges in pair order, first pair most significant
// (three features: code = 4·e(0,1) + 2·e(0,2) + e(1,2), 0..7). The string
// holds one character per window: the code as a digit '0'..'7' for up to three
// pairs, or from "0-9A-Za-z+/" (64 symbols) for up to six pairs; with more
// pairs the string is left empty (use codes).
// Deterministic and pure; O(frames · pairs).
#pragma once

#include "nodes/movement/g_test.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grounded::movement {

struct DependencyOptions {
  int window = 45;      // sliding window length in frames (thesis: 3 s × 15 fps)
  double alpha = 0.05;  // significance level of the G-test
};

struct DependencyGraphs {
  std::vector<std::pair<int, int>> pairs;  // feature pair of each edge column
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> edges;  // windows × pairs, 0/1
  Eigen::MatrixXd p_values;                // windows × pairs
  std::vector<int> edge_counts;            // per window
  std::vector<std::uint32_t> codes;        // per window
  std::string string;                      // one character per window (see above)
};

// Lexicographic feature pairs for `features` features.
std::vector<std::pair<int, int>> feature_pairs(int features);

// Throws std::invalid_argument when a value is not 0 or 1 (naming row and
// column), features < 2 or > 8, window < 2, or alpha outside (0, 1).
DependencyGraphs dependency_graphs(const Eigen::MatrixXd& movement, const DependencyOptions& options = {});

}  // namespace grounded::movement
