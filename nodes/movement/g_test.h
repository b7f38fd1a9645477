// G-test of independence on a 2×2 contingency table (Griffith 2011 §6.3.4;
// Sokal & Rohlf 1994):
//   G = 2 Σ_ij N_ij ln(N_ij N / (N_i· N_·j)),  with 0·ln 0 = 0 (empty cells add 0);
//   p = 1 − F_χ²₁(G) = erfc(√(G/2))   (one degree of freedom);
//   dependent (an edge) iff p < alpha.
// No Yates or Williams correction (the thesis uses none; note that scipy's
// chi2_contingency applies Yates unless correction=False).
//
// Zero margin: when a row or column sum is 0 (one signal constant over the
// table, e.g. a feature that never moved, or both moving in every frame), the
// expected counts are undefined (scipy raises). We report G = 0, p = 1 and
// defined = false: a constant signal carries no evidence of dependence, so
// such a table never yields an edge. An all-zero table is treated the same.
#pragma once

#include <cstdint>

namespace grounded::movement {

// n[a][b] = number of frames where signal A is a and signal B is b (0 or 1).
struct Contingency2x2 {
  std::int64_t n[2][2] = {{0, 0}, {0, 0}};
  std::int64_t total() const { return n[0][0] + n[0][1] + n[1][0] + n[1][1]; }
};

struct GTestResult {
  double g = 0.0;        // G statistic (>= 0)
  double p = 1.0;        // p-value for one degree of freedom
  bool defined = false;  // false when a margin is zero (see above)
};

// Throws std::invalid_argument on a negative count.
GTestResult g_test(const Contingency2x2& table);

// p < alpha. Throws std::invalid_argument unless 0 < alpha < 1.
bool dependent(const Contingency2x2& table, double alpha = 0.05);

}  // namespace grounded::movement
