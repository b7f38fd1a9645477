#include "nodes/sequence/substitution.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::sequence {

void check_grid(Grid grid) {
  if (grid.rows < 1 || grid.cols < 1) {
    throw std::invalid_argument("grid: rows and cols must be at least 1, got " + std::to_string(grid.rows) +
                                "x" + std::to_string(grid.cols));
  }
  if (static_cast<long long>(grid.rows) * grid.cols > 65536) {
    throw std::invalid_argument("grid: at most 65536 nodes, got " + std::to_string(grid.rows) + "x" +
                                std::to_string(grid.cols));
  }
}

SubstitutionTable grid_substitution(Grid grid) {
  check_grid(grid);
  const int m = grid.rows * grid.cols;
  SubstitutionTable table{m, std::vector<float>(static_cast<std::size_t>(m) * m)};
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      const int dr = a / grid.cols - b / grid.cols;
      const int dc = a % grid.cols - b % grid.cols;
      // dr² + dc² < 2^24 is exact in float, so sqrtf rounds the true distance once.
      table.cost[static_cast<std::size_t>(a) * m + b] = std::sqrt(static_cast<float>(dr * dr + dc * dc));
    }
  }
  return table;
}

SubstitutionTable unit_substitution(int symbols) {
  if (symbols < 1) throw std::invalid_argument("symbols: must be at least 1, got " + std::to_string(symbols));
  SubstitutionTable table{symbols, std::vector<float>(static_cast<std::size_t>(symbols) * symbols, 1.0f)};
  for (int a = 0; a < symbols; ++a) table.cost[static_cast<std::size_t>(a) * symbols + a] = 0.0f;
  return table;
}

double grid_distance(Grid grid, int a, int b) {
  const double dr = a / grid.cols - b / grid.cols;
  const double dc = a % grid.cols - b % grid.cols;
  return std::sqrt(dr * dr + dc * dc);
}

void check_states(std::span<const int> states, int symbols, const std::string& where) {
  for (std::size_t p = 0; p < states.size(); ++p) {
    if (states[p] < 0 || states[p] >= symbols) {
      throw std::invalid_argument(where + ", position " + std::to_string(p) + ": state " +
                                  std::to_string(states[p]) + " is outside 0.." + std::to_string(symbols - 1));
    }
  }
}

void check_table(const SubstitutionTable& table) {
  const int m = table.symbols;
  if (m < 1) throw std::invalid_argument("substitution: symbols must be at least 1, got " + std::to_string(m));
  if (table.cost.size() != static_cast<std::size_t>(m) * m) {
    throw std::invalid_argument("substitution: expected " + std::to_string(m) + "x" + std::to_string(m) +
                                " costs, got " + std::to_string(table.cost.size()));
  }
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      const float c = table(a, b);
      if (!std::isfinite(c) || c < 0.0f) {
        throw std::invalid_argument("substitution: cost at row " + std::to_string(a) + ", column " +
                                    std::to_string(b) + " must be finite and >= 0");
      }
      if (c != table(b, a)) {
        throw std::invalid_argument("substitution: not symmetric at row " + std::to_string(a) + ", column " +
                                    std::to_string(b));
      }
    }
  }
}

}  // namespace grounded::sequence
