// Needleman–Wunsch and Levenshtein against Biopython's PairwiseAligner
// (python3-biopython, float64 substitution matrix, int32 sequences), the
// float oracle named in reference/algorithms.md §5.1 and §11.7. Skipped when
// /usr/bin/python3 lacks Bio.Align or numpy.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "nodes/sequence/all_pairs.h"
#include "nodes/sequence/levenshtein.h"
#include "nodes/sequence/needleman_wunsch.h"

namespace grounded::sequence {
namespace {

constexpr const char* kScript = R"(
import sys
import numpy as np
from Bio.Align import PairwiseAligner
rows, cols, gap = int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
seqs = [np.array([int(x) for x in line.split()], np.int32) for line in open(sys.argv[1]).read().splitlines()]
P = np.array([(k // cols, k % cols) for k in range(rows * cols)], float)
nw = PairwiseAligner()
nw.mode = 'global'
nw.substitution_matrix = -np.sqrt(((P[:, None] - P[None]) ** 2).sum(-1))
nw.open_gap_score = nw.extend_gap_score = -gap
lev = PairwiseAligner()
lev.mode = 'global'
lev.substitution_matrix = -(1.0 - np.eye(rows * cols))
lev.open_gap_score = lev.extend_gap_score = -1.0
for i in range(len(seqs)):
    for j in range(i, len(seqs)):
        if len(seqs[i]) == 0 or len(seqs[j]) == 0:
            continue
        print(i, j, repr(-nw.score(seqs[i], seqs[j])), repr(-lev.score(seqs[i], seqs[j])))
)";

bool have_biopython() {
  return std::system("/usr/bin/python3 -c 'import numpy, Bio.Align' >/dev/null 2>&1") == 0;
}

struct Oracle {
  int i, j;
  double nw, lev;
};

std::vector<Oracle> run_oracle(const std::vector<std::vector<int>>& seqs, Grid grid, double gap,
                               const std::string& tag) {
  const std::string dir = testing::TempDir();
  const std::string data = dir + "/align_bio_" + tag + ".txt", script = dir + "/align_bio.py";
  {
    std::ofstream s(script);
    s << kScript;
    std::ofstream d(data);
    for (const auto& seq : seqs) {
      for (std::size_t k = 0; k < seq.size(); ++k) d << (k ? " " : "") << seq[k];
      d << "\n";
    }
  }
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "/usr/bin/python3 " << script << " " << data << " " << grid.rows << " " << grid.cols << " " << gap;
  FILE* pipe = popen(cmd.str().c_str(), "r");
  std::vector<Oracle> out;
  if (pipe == nullptr) return out;
  Oracle o;
  while (std::fscanf(pipe, "%d %d %lf %lf", &o.i, &o.j, &o.nw, &o.lev) == 4) out.push_back(o);
  pclose(pipe);
  return out;
}

std::vector<std::vector<int>> random_sequences(int n, int max_len, int symbols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<int>> out(n);
  for (auto& s : out) {
    s.resize(1 + rng() % max_len);
    for (auto& v : s) v = static_cast<int>(rng() % symbols);
  }
  return out;
}

TEST(Biopython, NeedlemanWunschAndLevenshteinAgree) {
  if (!have_biopython()) GTEST_SKIP() << "/usr/bin/python3 with numpy and Bio.Align (python3-biopython) not found";
  const Grid grid{5, 7};  // not square, so rows and columns cannot be swapped unnoticed
  const auto seqs = random_sequences(24, 80, grid.rows * grid.cols, 99);
  for (double gap : {1.0, 0.75, 2.5}) {
    const auto oracle = run_oracle(seqs, grid, gap, std::to_string(static_cast<int>(gap * 100)));
    ASSERT_EQ(oracle.size(), seqs.size() * (seqs.size() + 1) / 2) << "python oracle failed, gap " << gap;
    AllPairsOptions options;
    options.gap = static_cast<float>(gap);
    const Eigen::MatrixXf fast = all_pairs_cost(seqs, grid, options);
    for (const Oracle& o : oracle) {
      const double exact = needleman_wunsch_cost(seqs[o.i], seqs[o.j], grid, gap);
      ASSERT_NEAR(exact, o.nw, 1e-9 * (1 + o.nw)) << o.i << "," << o.j << " gap " << gap;
      ASSERT_NEAR(fast(o.i, o.j), o.nw, 2e-5 * (1 + o.nw)) << o.i << "," << o.j << " gap " << gap;
      if (gap == 1.0) {
        ASSERT_EQ(static_cast<double>(levenshtein(seqs[o.i], seqs[o.j])), o.lev) << o.i << "," << o.j;
      }
    }
  }
}

}  // namespace
}  // namespace grounded::sequence
