#include "nodes/cluster/xmeans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "nodes/cluster/bic.h"
#include "nodes/eval/rng.h"
#include "tests/nodes/eval/python_peer.h"
#include "tests/error_of.h"

namespace grounded::cluster {
namespace {

// pyclustering's SIMPLE1 and SIMPLE7 (reference/algorithms.md §1.3).
Eigen::MatrixXd simple1() {
  Eigen::MatrixXd d(10, 2);
  d << 3.522979, 5.487981, 3.768699, 5.364477, 3.423602, 5.419900, 3.803905, 5.389491, 3.936690,
      5.663041, 6.968136, 7.755556, 6.750795, 7.269541, 6.593196, 7.850364, 6.978178, 7.609850,
      6.554487, 7.498119;
  return d;
}

Eigen::MatrixXd simple7() {
  const std::vector<double> v = {-2.65617759433, -2.05137318519, -2.65688557978, -2.16958378946,
                                 -2.18865771721, -2.99500597119, -2.80258672219, -2.2225721641,
                                 -2.6142214967,  -2.675968428,   4.32872256557,  4.11915338613,
                                 4.09161574268,  4.79095614369,  4.03637367918,  4.88716113831,
                                 4.18586756767,  4.18240224698,  4.70646249673,  4.45684674024};
  return Eigen::Map<const Eigen::VectorXd>(v.data(), 20);
}

Eigen::MatrixXd column(std::initializer_list<double> v) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), 1);
  Eigen::Index i = 0;
  for (double x : v) m(i++, 0) = x;
  return m;
}

std::vector<int> sorted_sizes(const XMeansResult& r) {
  std::vector<int> s(static_cast<std::size_t>(r.k), 0);
  for (int l : r.labels) ++s[l];
  std::sort(s.begin(), s.end());
  return s;
}

// Region-level BIC of SIMPLE1 as one cluster and as its two halves.
std::pair<double, double> simple1_bic(BicVariant v) {
  const Eigen::MatrixXd X = simple1().transpose();
  const std::vector<int> parent(10, 0);
  const std::vector<int> halves = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
  Eigen::MatrixXd c(2, 2);
  c.col(0) = X.leftCols(5).rowwise().mean();
  c.col(1) = X.rightCols(5).rowwise().mean();
  return {bic(X, parent, X.rowwise().mean(), v), bic(X, halves, c, v)};
}

TEST(Bic, PyclusteringVariantPublicVector) {
  const auto [parent, children] = simple1_bic(BicVariant::pyclustering);
  EXPECT_NEAR(parent, -30.9073763455, 1e-9);
  EXPECT_NEAR(children, -7.0941689369, 1e-9);
}

TEST(Bic, CorrectedPellegMooreVector) {
  // Recomputed with numpy from the formula in bic.h (sigma^2 = SSE/(M(R-K)),
  // p = (K-1)+MK+1). For K = 2, M = 2 p equals ELKI's (K+1)M, so the children's
  // value also equals ELKI's -7.4443271844 in reference/algorithms.md §1.4.
  const auto [parent, children] = simple1_bic(BicVariant::pelleg_moore);
  EXPECT_NEAR(parent, -37.66528987197017, 1e-9);
  EXPECT_NEAR(children, -7.4443271844104215, 1e-9);
}

TEST(Bic, ZeroVarianceChildrenScoreInfinity) {
  const Eigen::MatrixXd X = column({10, 10, 20, 20}).transpose();
  EXPECT_NEAR(bic(X, std::vector<int>(4, 0), X.rowwise().mean(), BicVariant::pyclustering),
              -13.575164288578545, 1e-12);
  Eigen::MatrixXd c(1, 2);
  c << 10, 20;
  const std::vector<int> halves = {0, 0, 1, 1};
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bic(X, halves, c, BicVariant::pyclustering), inf);
  EXPECT_EQ(bic(X, halves, c, BicVariant::pelleg_moore), inf);
  // R <= K: pyclustering says +inf, the corrected variant refuses (-inf).
  const Eigen::MatrixXd two = column({1, 2}).transpose();
  Eigen::MatrixXd c2(1, 2);
  c2 << 1, 2;
  EXPECT_EQ(bic(two, std::vector<int>{0, 1}, c2, BicVariant::pyclustering), inf);
  EXPECT_EQ(bic(two, std::vector<int>{0, 1}, c2, BicVariant::pelleg_moore), -inf);
}

TEST(Bic, ParsesVariantNames) {
  EXPECT_EQ(parse_bic_variant("pelleg_moore"), BicVariant::pelleg_moore);
  EXPECT_EQ(parse_bic_variant("pyclustering"), BicVariant::pyclustering);
  const std::string unknown = grounded::testing::error_of<std::invalid_argument>([] { parse_bic_variant("weka"); });
  EXPECT_NE(unknown.find("bic: unknown variant 'weka'"), std::string::npos) << unknown;
}

class XMeansBoth : public ::testing::TestWithParam<BicVariant> {};

TEST_P(XMeansBoth, Simple1FindsTwoClustersOfFive) {
  for (std::uint64_t seed : {0u, 1u, 2u, 3u, 4u}) {
    const XMeansResult r = xmeans(simple1(), {.bic = GetParam(), .seed = seed});
    EXPECT_EQ(sorted_sizes(r), (std::vector<int>{5, 5})) << "seed " << seed;
    EXPECT_EQ(r.labels[0], r.labels[4]);
    EXPECT_NE(r.labels[0], r.labels[5]);
  }
}

TEST_P(XMeansBoth, KMaxOneGivesOneCluster) {
  const XMeansResult r = xmeans(simple1(), {.k_max = 1, .bic = GetParam()});
  EXPECT_EQ(r.k, 1);
  EXPECT_EQ(r.labels, std::vector<int>(10, 0));
  EXPECT_NEAR(r.centers(0, 0), simple1().col(0).mean(), 1e-12);
}

TEST(XMeans, OneDimensionalSimple7PyclusteringVariant) {
  const XMeansResult r = xmeans(simple7(), {.bic = BicVariant::pyclustering, .seed = 5});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{10, 10}));
}

TEST(XMeans, OneDimensionalSimple7PellegMooreNeverMixesTheTwoGroups) {
  // With one penalty instead of K the corrected BIC also splits the visible
  // sub-groups of SIMPLE7 (e.g. -2.05..-2.22 against -2.61..-2.99), so only
  // the gap at 0 is asserted here.
  const XMeansResult r = xmeans(simple7(), {.seed = 5});
  EXPECT_GE(r.k, 2);
  for (int i = 0; i < 10; ++i) {
    for (int j = 10; j < 20; ++j) EXPECT_NE(r.labels[i], r.labels[j]);
  }
}

TEST_P(XMeansBoth, FourGroupsOfDuplicates) {
  // pyclustering's test: [0]*10+[5]*10+[10]*10+[15]*10 from [[0.5],[5.5],[10.5],[15.5]].
  std::vector<double> v;
  for (double c : {0.0, 5.0, 10.0, 15.0}) v.insert(v.end(), 10, c);
  Eigen::MatrixXd m = Eigen::Map<Eigen::VectorXd>(v.data(), 40);
  const XMeansResult r =
      xmeans(m, {.bic = GetParam(), .seed = 9, .initial_centers = column({0.5, 5.5, 10.5, 15.5})});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{10, 10, 10, 10}));
  EXPECT_EQ(r.sse, 0.0);
}

TEST(XMeans, FourGroupsOfDuplicatesFromOneCentrePellegMoore) {
  std::vector<double> v;
  for (double c : {0.0, 5.0, 10.0, 15.0}) v.insert(v.end(), 10, c);
  Eigen::MatrixXd m = Eigen::Map<Eigen::VectorXd>(v.data(), 40);
  const XMeansResult r = xmeans(m, {.seed = 9});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{10, 10, 10, 10}));
}

TEST_P(XMeansBoth, ZeroVarianceRegionSplits) {
  // annoviko/pyclustering#407: [[0],[0],[10],[10],[20],[20]] from [[5],[20]] -> [2,2,2].
  const XMeansResult r = xmeans(column({0, 0, 10, 10, 20, 20}),
                                {.bic = GetParam(), .initial_centers = column({5, 20})});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{2, 2, 2}));
}

TEST_P(XMeansBoth, OnePoint) {
  Eigen::MatrixXd p(1, 3);
  p << 1, 2, 3;
  const XMeansResult r = xmeans(p, {.k_min = 2, .k_max = 5, .bic = GetParam()});
  EXPECT_EQ(r.k, 1);
  EXPECT_EQ(r.labels, std::vector<int>{0});
  EXPECT_EQ(r.sse, 0.0);
}

TEST_P(XMeansBoth, AllIdenticalPointsStayOneCluster) {
  const Eigen::MatrixXd p = Eigen::MatrixXd::Constant(12, 2, 4.5);
  const XMeansResult r = xmeans(p, {.k_min = 3, .k_max = 10, .bic = GetParam()});
  EXPECT_EQ(r.k, 1);
  EXPECT_EQ(r.labels, std::vector<int>(12, 0));
}

TEST_P(XMeansBoth, KMaxAboveNIsAllowed) {
  const XMeansResult r = xmeans(column({0, 100, 200}), {.k_max = 50, .bic = GetParam()});
  EXPECT_GE(r.k, 1);
  EXPECT_LE(r.k, 3);
}

TEST_P(XMeansBoth, SameSizeDataAndCentres) {
  // pyclustering C++ test same_size_data_and_centers -> [1,1,1,1].
  const XMeansResult r =
      xmeans(column({1, 2, 3, 4}), {.bic = GetParam(), .initial_centers = column({1, 2, 3, 4})});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{1, 1, 1, 1}));
}

TEST_P(XMeansBoth, DeterministicForASeed) {
  eval::Rng rng(42);
  Eigen::MatrixXd p(300, 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    for (Eigen::Index j = 0; j < 3; ++j) p(i, j) = eval::uniform01(rng) + 3.0 * static_cast<double>(i % 4);
  }
  const XMeansResult a = xmeans(p, {.bic = GetParam(), .seed = 17});
  const XMeansResult b = xmeans(p, {.bic = GetParam(), .seed = 17});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.bic, b.bic);  // bit-identical
  EXPECT_TRUE(a.centers == b.centers);
}

INSTANTIATE_TEST_SUITE_P(Variants, XMeansBoth,
                         ::testing::Values(BicVariant::pelleg_moore, BicVariant::pyclustering),
                         [](const auto& info) {
                           return info.param == BicVariant::pelleg_moore ? "pelleg_moore"
                                                                         : "pyclustering";
                         });

// The 1 000 pushes of chapter 4 at seed 2 (session 24): f1 in 0..1, f2 in pixels with a long
// tail and two far outliers. From one class the natural split (the pushes that moved together
// against the rest) lowers Pelleg and Moore's BIC a little, the outliers' split raises it: with
// one 2-means run per split test, whichever its seeds fall into decides whether X-means gets
// past one class (the run itself stopped there).
Eigen::MatrixXd chapter4_pushes() {
  const std::string path = std::string(GROUNDED_SOURCE_DIR) + "/tests/nodes/cluster/data/ch4_pushes_seed2.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;  // else the tests below would fail on an empty matrix
  std::vector<double> v;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    v.push_back(std::stod(line.substr(0, comma)));
    v.push_back(std::stod(line.substr(comma + 1)));
  }
  Eigen::MatrixXd d(static_cast<Eigen::Index>(v.size() / 2), 2);
  for (Eigen::Index i = 0; i < d.rows(); ++i) d.row(i) << v[2 * i], v[2 * i + 1];
  return d;
}

TEST(XMeans, SeveralSplitTriesDoNotStopAtOneClassWhereOneRunCan) {
  const Eigen::MatrixXd d = chapter4_pushes();
  ASSERT_EQ(d.rows(), 1000);
  int stopped_at_one = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    XMeansOptions o{.k_min = 1, .k_max = 6, .seed = seed};
    stopped_at_one += xmeans(d, o).k == 1;
    o.split_tries = 5;
    EXPECT_GT(xmeans(d, o).k, 1) << "seed " << seed;
  }
  std::printf("one 2-means run per split test: one class at %d of 40 seeds\n", stopped_at_one);
  EXPECT_GT(stopped_at_one, 0) << "the data no longer show what the option is for";
}

TEST(XMeans, OneSplitTryIsTheDefaultAndZeroIsRefused) {
  const Eigen::MatrixXd d = chapter4_pushes();
  XMeansOptions o{.k_min = 1, .k_max = 6, .seed = 3};
  const XMeansResult a = xmeans(d, o);
  o.split_tries = 1;
  const XMeansResult b = xmeans(d, o);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.bic, b.bic);
  o.split_tries = 0;
  EXPECT_THROW(xmeans(d, o), std::invalid_argument);
}

TEST(XMeans, EmptyClusterIsDropped) {
  // The centre at 1000 attracts no point: k-means drops it instead of keeping
  // an empty cluster (and a NaN centre).
  const XMeansResult r = xmeans(column({0, 0.1, 0.2, 0.3}),
                                {.k_min = 2, .k_max = 2, .initial_centers = column({0.1, 1000})});
  EXPECT_EQ(r.k, 1);
  EXPECT_EQ(r.labels, std::vector<int>(4, 0));
  EXPECT_NEAR(r.centers(0, 0), 0.15, 1e-15);
}

TEST(XMeans, NanNamesRowAndColumn) {
  Eigen::MatrixXd p = simple1();
  p(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(grounded::testing::error_of<std::invalid_argument>([&] { xmeans(p); }), "points: NaN at row 3, column 1");
}

// A finite value whose square overflows would give inf distances and then NaN centres, labels
// that mean nothing; it is refused, named, before anything is clustered. 1e150 itself is fine.
TEST(XMeans, RefusesAValueTooLargeToSquareNamingIt) {
  Eigen::MatrixXd p = simple1();
  p(2, 0) = -1e200;
  EXPECT_EQ(grounded::testing::error_of<std::invalid_argument>([&] { xmeans(p); }),
            "points: value -1e+200 at row 2, column 0 is too large (|v| > 1e+150: squares and sums would "
            "overflow); rescale the data");
  p(2, 0) = 1e150;
  const XMeansResult r = xmeans(p);
  EXPECT_TRUE(std::isfinite(r.sse));
  EXPECT_TRUE(r.centers.allFinite());
}

TEST(XMeans, RejectsBadParameters) {
  EXPECT_THROW(xmeans(Eigen::MatrixXd(0, 2)), std::invalid_argument);
  EXPECT_THROW(xmeans(simple1(), {.k_min = 0}), std::invalid_argument);
  EXPECT_THROW(xmeans(simple1(), {.k_min = 4, .k_max = 3}), std::invalid_argument);
  EXPECT_THROW(xmeans(simple1(), {.initial_centers = Eigen::MatrixXd::Zero(2, 3)}),
               std::invalid_argument);
}

// pyclustering ships its samples; read one when the package is installed.
Eigen::MatrixXd read_sample(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    double x = 0.0;
    while (s >> x) row.push_back(x);
    if (!row.empty()) rows.push_back(row);
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()),
                    rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j];
  }
  return m;
}

const char* kSamples = "/usr/share/pyclustering/samples/samples/";

TEST(XMeans, PyclusteringSampleSuite) {
  if (!std::filesystem::exists(kSamples)) GTEST_SKIP() << "python3-pyclustering not installed";
  struct Case {
    const char* file;
    std::vector<double> centres;
    int dim;
    std::vector<int> expected;
  };
  const std::vector<Case> cases = {
      {"simple/Simple02.data", {3.5, 4.8, 6.9, 7, 7.5, 0.5}, 2, {5, 8, 10}},
      {"simple/Simple03.data", {0.2, 0.1, 4.0, 1.0, 2.0, 2.0, 2.3, 3.9}, 2, {10, 10, 10, 30}},
      {"simple/Simple04.data", {1.5, 0, 1.5, 2, 1.5, 4, 1.5, 6, 1.5, 8}, 2, {15, 15, 15, 15, 15}},
      {"simple/Simple05.data", {0, 1, 0, 0}, 2, {15, 15, 15, 15}},
      {"simple/Simple08.data", {-2, 3, 6, 12}, 1, {15, 20, 30, 80}},
      {"simple/Simple09.data", {3, 6}, 1, {10, 20}},
      {"simple/Simple10.data", {0.0, 0.3, 4.5, 3.4, 10.1, 10.6}, 2, {11, 11, 11}},
      {"fcps/TwoDiamonds.data", {0.8, 0.2}, 2, {400, 400}},
  };
  for (const Case& c : cases) {
    const Eigen::MatrixXd p = read_sample(std::string(kSamples) + c.file);
    ASSERT_GT(p.rows(), 0) << c.file;
    const Eigen::MatrixXd start = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                                                 Eigen::RowMajor>>(
        c.centres.data(), static_cast<Eigen::Index>(c.centres.size()) / c.dim, c.dim);
    for (BicVariant v : {BicVariant::pyclustering, BicVariant::pelleg_moore}) {
      const XMeansResult r =
          xmeans(p, {.bic = v, .seed = 1000, .tolerance = 0.025, .initial_centers = start});
      EXPECT_EQ(sorted_sizes(r), c.expected)
          << c.file << (v == BicVariant::pyclustering ? " pyclustering" : " pelleg_moore");
    }
  }
}

// Peer: pyclustering's own BIC on random partitions, and its X-means on blobs.
TEST(XMeans, AgreesWithPyclustering) {
  if (!test::python_has("pyclustering numpy")) GTEST_SKIP() << "python3-pyclustering not installed";
  eval::Rng rng(2024);
  const int n = 150;
  std::vector<double> flat;
  std::vector<int> split;
  for (int i = 0; i < n; ++i) {
    const int blob = i % 3;
    // Approximately Gaussian (sum of uniforms), well separated blobs.
    for (int j = 0; j < 2; ++j) {
      double g = 0.0;
      for (int t = 0; t < 6; ++t) g += eval::uniform01(rng) - 0.5;
      flat.push_back(g + 8.0 * blob * (j == 0 ? 1.0 : 0.5));
    }
    split.push_back(static_cast<int>(eval::uniform_below(rng, 3)));
  }
  const Eigen::MatrixXd p =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(flat.data(), n, 2);
  const std::string script =
      // Debian's pyclustering 0.10.1.2 calls numpy.warnings, gone in numpy 1.24.
      "import numpy as np, warnings\nwarnings.filterwarnings('ignore')\nnp.warnings = warnings\n"
      "from pyclustering.cluster.xmeans import xmeans\n"
      "d = np.array(" + test::py_list(flat) + ").reshape(-1, 2).tolist()\n"
      "lab = " + test::py_list(split) + "\n"
      "x = xmeans(d, [[0.0, 0.0]], 20, 0.025, ccore=False, random_state=3)\n"
      "bic = x._xmeans__bayesian_information_criterion\n"
      "cl = [[i for i in range(len(d)) if lab[i] == k] for k in range(3)]\n"
      "ce = [np.mean([d[i] for i in c], axis=0).tolist() for c in cl]\n"
      "print(repr(bic([list(range(len(d)))], [np.mean(d, axis=0).tolist()])), repr(bic(cl, ce)))\n"
      "x.process()\n"
      "print(' '.join(str(s) for s in sorted(len(c) for c in x.get_clusters())))\n";
  const std::vector<double> v = test::parse_doubles(test::run_python(script));
  ASSERT_EQ(v.size(), 5u);
  const Eigen::MatrixXd X = p.transpose();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 3);
  std::vector<double> count(3, 0.0);
  for (int i = 0; i < n; ++i) {
    c.col(split[i]) += X.col(i);
    count[split[i]] += 1.0;
  }
  for (int k = 0; k < 3; ++k) c.col(k) /= count[k];
  EXPECT_NEAR(bic(X, std::vector<int>(n, 0), X.rowwise().mean(), BicVariant::pyclustering), v[0], 1e-9);
  EXPECT_NEAR(bic(X, split, c, BicVariant::pyclustering), v[1], 1e-9);
  Eigen::MatrixXd start = Eigen::MatrixXd::Zero(1, 2);
  const XMeansResult r =
      xmeans(p, {.bic = BicVariant::pyclustering, .tolerance = 0.025, .initial_centers = start});
  EXPECT_EQ(sorted_sizes(r), (std::vector<int>{static_cast<int>(v[2]), static_cast<int>(v[3]),
                                               static_cast<int>(v[4])}));
}

}  // namespace
}  // namespace grounded::cluster
