#include "nodes/sequence/levenshtein.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace grounded::sequence {

namespace {

template <class T>
std::size_t edit_distance(std::span<const T> a, std::span<const T> b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({diag + (a[i - 1] == b[j - 1] ? 0 : 1), up + 1, row[j - 1] + 1});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::size_t levenshtein(std::string_view a, std::string_view b) {
  return edit_distance<char>(std::span<const char>(a.data(), a.size()), std::span<const char>(b.data(), b.size()));
}

std::size_t levenshtein(std::span<const int> a, std::span<const int> b) { return edit_distance<int>(a, b); }

Eigen::MatrixXf levenshtein_all_pairs(std::span<const std::string> strings, int threads, Isa isa) {
  // Compact alphabet: byte values in increasing order → 0..m−1, so the unit
  // table is as small as the strings allow.
  std::array<int, 256> code{};
  code.fill(-1);
  for (const auto& s : strings) {
    for (unsigned char c : s) code[c] = 0;
  }
  int symbols = 0;
  for (int& c : code) {
    if (c == 0) c = symbols++;
  }
  std::vector<std::vector<int>> sequences;
  sequences.reserve(strings.size());
  for (const auto& s : strings) {
    std::vector<int> states(s.size());
    std::transform(s.begin(), s.end(), states.begin(), [&](char c) { return code[static_cast<unsigned char>(c)]; });
    sequences.push_back(std::move(states));
  }
  AllPairsOptions options;
  options.gap = 1.0f;
  options.threads = threads;
  options.isa = isa;
  return all_pairs_cost(sequences, unit_substitution(std::max(symbols, 1)), options);
}

}  // namespace grounded::sequence
