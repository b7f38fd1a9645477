// All-pairs kernels against the scalar float reference, bit for bit; thread
// counts; symmetry; sub-matrices.
#include "nodes/sequence/all_pairs.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace grounded::sequence {
namespace {

std::vector<std::vector<int>> random_sequences(int n, int min_len, int max_len, int symbols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> length(min_len, max_len), state(0, symbols - 1);
  std::vector<std::vector<int>> out(n);
  for (auto& s : out) {
    s.resize(length(rng));
    // SOM-like: runs of a state with small moves, so alignments are not trivial.
    int x = state(rng);
    for (auto& v : s) {
      if (rng() % 4 == 0) x = state(rng);
      v = x;
    }
  }
  return out;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_matches_reference(const std::vector<std::vector<int>>& seqs, const SubstitutionTable& table,
                              const Eigen::MatrixXf& m, float gap, const char* label) {
  const int n = static_cast<int>(seqs.size());
  ASSERT_EQ(m.rows(), n);
  ASSERT_EQ(m.cols(), n);
  int mismatches = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const float want = needleman_wunsch_cost(seqs[i], seqs[j], table, gap);
      if (!same_bits(m(i, j), want) && ++mismatches <= 5) {
        ADD_FAILURE() << label << ": (" << i << ", " << j << ") lengths " << seqs[i].size() << "x"
                      << seqs[j].size() << ": " << m(i, j) << " != reference " << want;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << label;
}

std::vector<Isa> simd_isas() {
  std::vector<Isa> out;
  for (Isa isa : {Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (isa_supported(isa)) out.push_back(isa);
  }
  return out;
}

TEST(AllPairs, EverySimdPathEqualsScalarReferenceBitForBit) {
  // Lengths 1..200 on a 10x10 grid cross column-block and strip boundaries
  // (every remainder of the strip height occurs), with a non-round gap.
  const auto seqs = random_sequences(45, 1, 200, 100, 7);
  const SubstitutionTable table = grid_substitution({10, 10});
  for (Isa isa : simd_isas()) {
    for (float gap : {1.0f, 0.7f}) {
      AllPairsOptions options;
      options.isa = isa;
      options.gap = gap;
      expect_matches_reference(seqs, table, all_pairs_cost(seqs, table, options), gap, isa_name(isa));
    }
  }
}

TEST(AllPairs, SmallGridLongSequences) {
  const auto seqs = random_sequences(20, 150, 420, 36, 11);
  const SubstitutionTable table = grid_substitution({6, 6});
  for (Isa isa : simd_isas()) {
    AllPairsOptions options;
    options.isa = isa;
    expect_matches_reference(seqs, table, all_pairs_cost(seqs, table, options), 1.0f, isa_name(isa));
  }
}

TEST(AllPairs, ScalarIsaIsTheReference) {
  const auto seqs = random_sequences(12, 1, 40, 16, 3);
  const SubstitutionTable table = grid_substitution({4, 4});
  AllPairsOptions options;
  options.isa = Isa::kScalar;
  options.threads = 2;
  expect_matches_reference(seqs, table, all_pairs_cost(seqs, table, options), 1.0f, "scalar");
}

TEST(AllPairs, ThreadCountDoesNotChangeABit) {
  const auto seqs = random_sequences(150, 20, 120, 100, 5);
  const Grid grid{10, 10};
  AllPairsOptions one;
  one.threads = 1;
  AllPairsOptions two = one;
  two.threads = 2;
  AllPairsOptions five = one;
  five.threads = 5;
  const Eigen::MatrixXf a = all_pairs_cost(seqs, grid, one);
  const Eigen::MatrixXf b = all_pairs_cost(seqs, grid, two);
  const Eigen::MatrixXf c = all_pairs_cost(seqs, grid, five);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.size()), 0);
  EXPECT_EQ(std::memcmp(a.data(), c.data(), sizeof(float) * a.size()), 0);
}

TEST(AllPairs, SymmetricWithZeroDiagonal) {
  const auto seqs = random_sequences(70, 1, 90, 36, 9);
  const Eigen::MatrixXf m = all_pairs_cost(seqs, Grid{6, 6});
  for (int i = 0; i < m.rows(); ++i) {
    EXPECT_EQ(m(i, i), 0.0f);
    for (int j = 0; j < i; ++j) ASSERT_TRUE(same_bits(m(i, j), m(j, i))) << i << "," << j;
  }
  EXPECT_GT(m.maxCoeff(), 0.0f);
}

TEST(AllPairs, OrderOfSequencesDoesNotMatter) {
  auto seqs = random_sequences(30, 5, 60, 16, 21);
  const Eigen::MatrixXf m = all_pairs_cost(seqs, Grid{4, 4});
  std::vector<std::vector<int>> reversed(seqs.rbegin(), seqs.rend());
  const Eigen::MatrixXf r = all_pairs_cost(reversed, Grid{4, 4});
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) ASSERT_TRUE(same_bits(m(i, j), r(n - 1 - i, n - 1 - j)));
  }
}

TEST(AllPairs, EmptySequencesAndTinyInputs) {
  const std::vector<std::vector<int>> seqs{{}, {0, 1, 2}, {}, {3}};
  const SubstitutionTable table = grid_substitution({2, 2});
  const Eigen::MatrixXf m = all_pairs_cost(seqs, table);
  expect_matches_reference(seqs, table, m, 1.0f, "auto");
  EXPECT_EQ(m(0, 1), 3.0f);
  EXPECT_EQ(m(0, 2), 0.0f);
  EXPECT_EQ(all_pairs_cost(std::vector<std::vector<int>>{}, Grid{2, 2}).size(), 0);
  const std::vector<std::vector<int>> one{{0, 0, 0}};
  EXPECT_EQ(all_pairs_cost(one, Grid{1, 1})(0, 0), 0.0f);
}

TEST(AllPairs, SubmatrixTakesRowsAndColumnsWithoutRealigning) {
  const auto seqs = random_sequences(25, 5, 50, 36, 13);
  const Eigen::MatrixXf m = all_pairs_cost(seqs, Grid{6, 6});
  const std::vector<int> idx{7, 2, 2, 24};
  const Eigen::MatrixXf s = submatrix(m, idx);
  ASSERT_EQ(s.rows(), 4);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(s(r, c), m(idx[r], idx[c]));
  }
  // Equal to aligning the subset itself.
  std::vector<std::vector<int>> subset;
  for (int i : idx) subset.push_back(seqs[i]);
  const Eigen::MatrixXf direct = all_pairs_cost(subset, Grid{6, 6});
  EXPECT_EQ(std::memcmp(direct.data(), s.data(), sizeof(float) * s.size()), 0);
  EXPECT_THROW(submatrix(m, std::vector<int>{25}), std::invalid_argument);
  EXPECT_THROW(submatrix(m, std::vector<int>{-1}), std::invalid_argument);
  EXPECT_THROW(submatrix(Eigen::MatrixXd(2, 3), std::vector<int>{0}), std::invalid_argument);
}

TEST(AllPairs, RejectsBadInputNamingTheSequence) {
  const std::vector<std::vector<int>> seqs{{0, 1}, {2, 36, 1}};
  try {
    all_pairs_cost(seqs, Grid{6, 6});
    FAIL() << "state 36 accepted on a 6x6 grid";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sequences: sequence 1, position 1: state 36 is outside 0..35");
  }
  AllPairsOptions options;
  options.threads = 0;
  EXPECT_THROW(all_pairs_cost(seqs, Grid{7, 7}, options), std::invalid_argument);
  options = {};
  options.gap = 0.0f;
  EXPECT_THROW(all_pairs_cost(seqs, Grid{7, 7}, options), std::invalid_argument);
  SubstitutionTable asym = unit_substitution(40);
  asym.cost[1] = 2.0f;
  EXPECT_THROW(all_pairs_cost(seqs, asym), std::invalid_argument);
}

TEST(AllPairs, CellCount) {
  const std::vector<std::vector<int>> seqs{{0, 0}, {0, 0, 0}, {0}};
  EXPECT_DOUBLE_EQ(all_pairs_cells(seqs), 2 * 3 + 2 * 1 + 3 * 1);
}

}  // namespace
}  // namespace grounded::sequence
