// Substitution costs between the states of a sequence alphabet.
//
// Thesis §5.3.3: "the substitution cost is defined as the Euclidean distance
// between any two nodes in the SOM (each node in the 2D SOM has an x and a y
// coordinate)". A state is a SOM node id, node id = row·cols + col, so node k
// sits at grid coordinates (k / cols, k % cols) and
//   cost(a, b) = sqrt((row_a − row_b)² + (col_a − col_b)²)   (grid units).
// Levenshtein's edit distance is the same recursion with the 0/1 table.
//
// A SubstitutionTable is plain data (row-major symbols × symbols floats) and
// may be shared read-only between threads. Tables made here are symmetric
// with a zero diagonal; the all-pairs aligner requires symmetry.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace grounded::sequence {

// SOM grid shape; states are node ids 0 .. rows·cols − 1.
struct Grid {
  int rows = 0;
  int cols = 0;
};

struct SubstitutionTable {
  int symbols = 0;          // alphabet size m; states are 0 .. m − 1
  std::vector<float> cost;  // m × m, row-major: cost[a·m + b]

  float operator()(int a, int b) const { return cost[static_cast<std::size_t>(a) * symbols + b]; }
};

// Euclidean grid distance in float, computed as sqrtf of an exact integer, so
// every entry is the correctly rounded distance. Throws std::invalid_argument
// when rows or cols < 1, or rows·cols > 65536.
SubstitutionTable grid_substitution(Grid grid);

// 0 on the diagonal, 1 elsewhere (edit distance). Throws for symbols < 1.
SubstitutionTable unit_substitution(int symbols);

// Grid distance in double, for the double-precision pairwise aligner.
double grid_distance(Grid grid, int a, int b);

// Throws std::invalid_argument naming the position of the first state outside
// 0 .. symbols − 1: "<where>, position 12: state 37 is outside 0..35", where
// `where` names the sequence (e.g. "sequence 4").
void check_states(std::span<const int> states, int symbols, const std::string& where);

// Throws std::invalid_argument unless 1 ≤ rows, cols and rows·cols ≤ 65536.
void check_grid(Grid grid);

// Throws unless the table is square with `symbols` ≥ 1, holds only finite
// values ≥ 0, and is symmetric (the all-pairs matrix mirrors one triangle).
void check_table(const SubstitutionTable& table);

}  // namespace grounded::sequence
