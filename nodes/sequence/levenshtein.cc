#include "nodes/sequence/levenshtein.h"

#include <algorithm>
#include <array>
#include <climits>
#include <string>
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

namespace {

Eigen::MatrixXf unit_all_pairs(std::span<const std::vector<int>> sequences, int symbols, int threads, Isa isa) {
  AllPairsOptions options;
  options.gap = 1.0f;
  options.threads = threads;
  options.isa = isa;
  return all_pairs_cost(sequences, unit_substitution(std::max(symbols, 1)), options);
}

}  // namespace

Eigen::MatrixXf levenshtein_all_pairs(std::span<const std::vector<int>> sequences, int threads, Isa isa) {
  int max_symbol = 0;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    check_states(sequences[i], INT_MAX, "sequences: sequence " + std::to_string(i));
    for (int s : sequences[i]) max_symbol = std::max(max_symbol, s);
  }
  if (max_symbol >= 65536) {
    // Keep the unit table small: relabel the symbols that occur, in increasing order.
    std::vector<int> used;
    for (const auto& s : sequences) used.insert(used.end(), s.begin(), s.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::vector<std::vector<int>> relabelled(sequences.begin(), sequences.end());
    for (auto& s : relabelled) {
      for (int& v : s) v = static_cast<int>(std::lower_bound(used.begin(), used.end(), v) - used.begin());
    }
    return unit_all_pairs(relabelled, static_cast<int>(used.size()), threads, isa);
  }
  return unit_all_pairs(sequences, max_symbol + 1, threads, isa);
}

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
  return unit_all_pairs(sequences, symbols, threads, isa);
}

}  // namespace grounded::sequence
