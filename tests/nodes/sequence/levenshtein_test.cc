// Levenshtein distances: the edlib and classic vectors of
// reference/algorithms.md §6, and the SIMD all-pairs form.
#include "nodes/sequence/levenshtein.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace grounded::sequence {
namespace {

TEST(Levenshtein, PublicVectors) {
  EXPECT_EQ(levenshtein("telephone", "elephant"), 3u);
  EXPECT_EQ(levenshtein("", "elephant"), 8u);
  EXPECT_EQ(levenshtein("elephant", ""), 8u);
  EXPECT_EQ(levenshtein("TAAGGATGGTCCCATTC", "AAGGGGTCTCATATC"), 5u);
  EXPECT_EQ(levenshtein("kitten", "sitting"), 3u);
  EXPECT_EQ(levenshtein("flaw", "lawn"), 2u);
  EXPECT_EQ(levenshtein("intention", "execution"), 5u);
  EXPECT_EQ(levenshtein("same", "same"), 0u);
}

TEST(Levenshtein, StateSequences) {
  // reference/algorithms.md §5.2: the 3x3 NW vector pair has edit distance 4.
  const std::vector<int> a{0, 1, 2, 5, 8, 8, 7}, b{0, 0, 1, 4, 8, 7};
  EXPECT_EQ(levenshtein(a, b), 4u);
}

TEST(Levenshtein, AllPairsEqualsPairwiseOnEveryIsa) {
  // Dependency-graph strings: one 3-bit code ('0'..'7') per window.
  std::mt19937_64 rng(17);
  std::vector<std::string> strings{"", "0", "77", "telephone", "elephant"};
  for (int k = 0; k < 30; ++k) {
    std::string s(rng() % 90, '0');
    for (char& c : s) c = static_cast<char>('0' + rng() % 8);
    strings.push_back(s);
  }
  for (Isa isa : {Isa::kScalar, Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (!isa_supported(isa)) continue;
    const Eigen::MatrixXf d = levenshtein_all_pairs(strings, 2, isa);
    for (std::size_t i = 0; i < strings.size(); ++i) {
      for (std::size_t j = 0; j < strings.size(); ++j) {
        ASSERT_EQ(d(i, j), static_cast<float>(levenshtein(strings[i], strings[j])))
            << isa_name(isa) << " " << i << "," << j;
      }
    }
  }
  EXPECT_EQ(levenshtein_all_pairs(strings)(3, 4), 3.0f);
}

TEST(Levenshtein, AllPairsOfIntegerSequences) {
  const std::vector<std::vector<int>> seqs{{0, 1, 2, 5, 8, 8, 7}, {0, 0, 1, 4, 8, 7}, {}, {7, 100000, 7}};
  const Eigen::MatrixXf d = levenshtein_all_pairs(seqs, 2);
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    for (std::size_t j = 0; j < seqs.size(); ++j) {
      EXPECT_EQ(d(i, j), static_cast<float>(levenshtein(seqs[i], seqs[j]))) << i << "," << j;
    }
  }
  EXPECT_EQ(d(0, 1), 4.0f);
  const std::vector<std::vector<int>> bad{{0}, {1, -2}};
  EXPECT_THROW(levenshtein_all_pairs(bad), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sequence
