#include "nodes/sequence/needleman_wunsch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace grounded::sequence {

namespace {

// One routine for both precisions so that the float reference and the double
// version cannot drift apart. The candidate order matters only for the
// reader: min is exact, and (x + g) is monotone in x, so every order gives
// the same bits; the SIMD kernels use this one.
template <class T, class Sub>
T nw_rows(std::span<const int> a, std::span<const int> b, Sub sub, T gap) {
  std::vector<T> row(b.size() + 1);
  row[0] = T(0);
  for (std::size_t j = 1; j <= b.size(); ++j) row[j] = row[j - 1] + gap;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    T diag = row[0];
    row[0] = row[0] + gap;
    T left = row[0];
    const int ai = a[i - 1];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const T up = row[j];
      const T h = std::min(std::min(diag + sub(ai, b[j - 1]), up + gap), left + gap);
      diag = up;
      row[j] = h;
      left = h;
    }
  }
  return row[b.size()];
}

}  // namespace

void check_gap(double gap) {
  if (!std::isfinite(gap) || gap <= 0.0) {
    throw std::invalid_argument("gap: must be finite and > 0, got " + std::to_string(gap));
  }
}

double needleman_wunsch_cost(std::span<const int> a, std::span<const int> b, Grid grid, double gap) {
  check_gap(gap);
  check_grid(grid);
  const int m = grid.rows * grid.cols;
  check_states(a, m, "a");
  check_states(b, m, "b");
  return nw_rows<double>(a, b, [grid](int x, int y) { return grid_distance(grid, x, y); }, gap);
}

float needleman_wunsch_cost(std::span<const int> a, std::span<const int> b, const SubstitutionTable& table,
                            float gap) {
  check_gap(gap);
  check_states(a, table.symbols, "a");
  check_states(b, table.symbols, "b");
  if (table.symbols < 1 || table.cost.size() != static_cast<std::size_t>(table.symbols) * table.symbols) {
    check_table(table);  // throws with the shape message
  }
  return nw_rows<float>(a, b, [&table](int x, int y) { return table(x, y); }, gap);
}

}  // namespace grounded::sequence
