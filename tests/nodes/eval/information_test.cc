#include "nodes/eval/information.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "nodes/eval/agreement.h"
#include "nodes/eval/rng.h"
#include "tests/nodes/eval/python_peer.h"

namespace grounded::eval {
namespace {

// scikit-learn's test vectors (sklearn/metrics/cluster/tests/test_supervised.py),
// values recomputed in reference/algorithms.md §3.3.
const std::vector<int> kA = {1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3};
const std::vector<int> kB = {1, 1, 1, 1, 2, 1, 2, 2, 2, 2, 3, 1, 3, 3, 3, 2, 2};

TEST(Information, SklearnVectorsEntropyAndMutualInformation) {
  EXPECT_NEAR(entropy(kA) * std::numbers::ln2, 1.0950778621, 1e-9);
  EXPECT_NEAR(entropy(kB) * std::numbers::ln2, 1.0733836203, 1e-9);
  EXPECT_NEAR(mutual_information(kA, kB), 0.5918203727, 1e-9);
  EXPECT_NEAR(mutual_information(kA, kB) * std::numbers::ln2, 0.41022, 1e-5);
  // entropy([0,0,42]) = 0.6365141 nats
  const std::vector<int> e = {0, 0, 42};
  EXPECT_NEAR(entropy(e) * std::numbers::ln2, 0.6365141, 1e-7);
}

TEST(Information, InformationGainIsTheThesisFormulaAndEqualsMi) {
  EXPECT_NEAR(information_gain(kA, kB), mutual_information(kA, kB), 1e-12);
  // Hand-worked: truth 2 containers + 2 non-containers, clusters perfect -> 1 bit.
  EXPECT_DOUBLE_EQ(information_gain(std::vector<int>{0, 0, 1, 1}, std::vector<int>{5, 5, 7, 7}), 1.0);
  // One cluster for everything -> 0 (the thesis's grasp and move behaviours).
  EXPECT_DOUBLE_EQ(information_gain(std::vector<int>{0, 0, 1, 1}, std::vector<int>{3, 3, 3, 3}), 0.0);
}

TEST(Information, NmiNormalizations) {
  EXPECT_NEAR(nmi(kA, kB, NmiNormalization::arithmetic), 0.378349927872, 1e-11);
  EXPECT_NEAR(nmi(kA, kB, NmiNormalization::geometric), 0.378368863591, 1e-11);
  EXPECT_NEAR(nmi(kA, kB, NmiNormalization::min), 0.382173358125, 1e-11);
  EXPECT_NEAR(nmi(kA, kB, NmiNormalization::max), 0.374602242389, 1e-11);
  const std::vector<int> a = {0, 0, 0, 1, 1, 1}, b = {0, 0, 1, 1, 2, 2};
  EXPECT_NEAR(mutual_information(a, b) * std::numbers::ln2, 0.462098120373, 1e-11);
  EXPECT_NEAR(nmi(a, b), 0.529540578058, 1e-11);
  EXPECT_NEAR(nmi(a, b, NmiNormalization::arithmetic), 0.515803742979, 1e-11);
}

TEST(Information, NmiDegenerateConventions) {
  std::vector<int> ones(10, 1), range(10);
  for (int i = 0; i < 10; ++i) range[i] = i;
  EXPECT_DOUBLE_EQ(nmi(ones, range), 0.0);
  EXPECT_DOUBLE_EQ(nmi(std::vector<int>{}, std::vector<int>{}), 1.0);
  EXPECT_DOUBLE_EQ(nmi(std::vector<int>{0}, std::vector<int>{1}), 1.0);
  EXPECT_DOUBLE_EQ(nmi(std::vector<int>{0, 0, 0}, std::vector<int>{0, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(entropy(std::vector<int>{}), 0.0);
}

TEST(Information, MissingLabelsAreLeftOutPairwise) {
  const std::vector<int> a = {0, 0, 1, 1, -1, 1}, b = {4, 4, 5, 5, 4, -1};
  EXPECT_DOUBLE_EQ(nmi(a, b), 1.0);
  EXPECT_DOUBLE_EQ(information_gain(a, b), 1.0);
}

TEST(Information, LengthMismatchNamesBothInputs) {
  try {
    information_gain(std::vector<int>{0, 1}, std::vector<int>{0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("truth has 2 items but clusters has 1"), std::string::npos)
        << e.what();
  }
}

TEST(Information, ExpectedMutualInformationSklearnVector) {
  EXPECT_NEAR(expected_mutual_information(kA, kB) * std::numbers::ln2, 0.1504248026, 1e-9);
}

// Peer: scikit-learn on random labellings generated here.
TEST(Information, AgreesWithScikitLearn) {
  if (!test::python_has("sklearn numpy")) GTEST_SKIP() << "python3-sklearn not installed";
  Rng rng(7);
  std::vector<int> a(300), b(300);
  for (int i = 0; i < 300; ++i) {
    a[i] = static_cast<int>(uniform_below(rng, 4));
    b[i] = (uniform01(rng) < 0.6) ? a[i] : static_cast<int>(uniform_below(rng, 6));
  }
  const std::string out = test::run_python(
      "import numpy as np\n"
      "from sklearn.metrics import normalized_mutual_info_score as nmi, mutual_info_score as mi\n"
      "from sklearn.metrics import adjusted_rand_score as ari\n"
      "from sklearn.metrics.cluster import expected_mutual_information, contingency_matrix\n"
      "a=" + test::py_list(a) + "\nb=" + test::py_list(b) + "\n"
      "print(repr(mi(a,b)/np.log(2)), repr(nmi(a,b,average_method='geometric')),\n"
      "      repr(nmi(a,b,average_method='arithmetic')), repr(ari(a,b)),\n"
      "      repr(expected_mutual_information(contingency_matrix(a,b), len(a))/np.log(2)))\n");
  const std::vector<double> v = test::parse_doubles(out);
  ASSERT_EQ(v.size(), 5u) << out;
  EXPECT_NEAR(mutual_information(a, b), v[0], 1e-12);
  EXPECT_NEAR(nmi(a, b, NmiNormalization::geometric), v[1], 1e-12);
  EXPECT_NEAR(nmi(a, b, NmiNormalization::arithmetic), v[2], 1e-12);
  EXPECT_NEAR(adjusted_rand_index(a, b), v[3], 1e-12);
  EXPECT_NEAR(expected_mutual_information(a, b), v[4], 1e-9);
}

}  // namespace
}  // namespace grounded::eval
