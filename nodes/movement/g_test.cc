// G-test of independence: Griffith 2011 eq. before (6.1), Sokal & Rohlf 1994.
#include "nodes/movement/g_test.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::movement {

GTestResult g_test(const Contingency2x2& table) {
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      if (table.n[a][b] < 0)
        throw std::invalid_argument("g_test: negative count at cell [" + std::to_string(a) + "][" +
                                    std::to_string(b) + "]");
  const double total = double(table.total());
  const double row[2] = {double(table.n[0][0] + table.n[0][1]), double(table.n[1][0] + table.n[1][1])};
  const double col[2] = {double(table.n[0][0] + table.n[1][0]), double(table.n[0][1] + table.n[1][1])};
  GTestResult r;
  if (row[0] == 0 || row[1] == 0 || col[0] == 0 || col[1] == 0) return r;
  double sum = 0.0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double o = double(table.n[a][b]);
      if (o > 0) sum += o * std::log(o * total / (row[a] * col[b]));
    }
  // Rounding can leave a tiny negative sum for an exactly independent table.
  r.g = std::max(0.0, 2.0 * sum);
  r.p = std::erfc(std::sqrt(r.g / 2.0));
  r.defined = true;
  return r;
}

bool dependent(const Contingency2x2& table, double alpha) {
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("g_test: alpha must be in (0, 1), got " + std::to_string(alpha));
  return g_test(table).p < alpha;
}

}  // namespace grounded::movement
