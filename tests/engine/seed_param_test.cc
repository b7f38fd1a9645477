// The run's seed: `--seed S`, or a graph's param `seed` (its own value or `--set seed=S`), which
// `--seed` sets too. `--set seed=S` reads S as `--seed` does (0..2^64-1, nothing else); giving
// both is an error, because one of them would go unused.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "engine/graph_loader.h"

namespace grounded {
namespace {

const char* kWithSeed = "graph: g\nparams:\n  trials: 2\n  seed: 4\nnodes: []\n";

GraphSpec load(const char* text, const LoadOptions& options, Diagnostics& d) {
  return load_graph_text(text, "g.yaml", options, d);
}

LoadOptions set_seed(const std::string& value) {
  LoadOptions o;
  o.overrides.emplace_back("seed", value);
  return o;
}

TEST(SeedParam, TheGraphsValueSetSeedAndSeedOptionAgree) {
  Diagnostics d;
  EXPECT_EQ(load(kWithSeed, {}, d).seed, 4u);
  const GraphSpec by_set = load(kWithSeed, set_seed("9"), d);
  LoadOptions flag;
  flag.seed = 9;
  const GraphSpec by_flag = load(kWithSeed, flag, d);
  ASSERT_TRUE(d.ok()) << d.to_string();
  EXPECT_EQ(by_set.seed, 9u);
  EXPECT_EQ(by_flag.seed, 9u);
  EXPECT_EQ(by_set.params, by_flag.params);
  EXPECT_EQ(by_set.params.at("seed"), 9);
  // The whole range, past what a YAML integer holds here (int64).
  const GraphSpec largest = load(kWithSeed, set_seed("18446744073709551615"), d);
  ASSERT_TRUE(d.ok()) << d.to_string();
  EXPECT_EQ(largest.seed, UINT64_MAX);
  EXPECT_EQ(largest.params.at("seed").get<std::uint64_t>(), UINT64_MAX);
}

TEST(SeedParam, SetSeedRefusesWhatIsNotAWholeNumberInRange) {
  for (const char* bad : {"-3", "18446744073709551616", "abc", "0x10", " 5", "2.5", ""}) {
    Diagnostics d;
    (void)load(kWithSeed, set_seed(bad), d);
    EXPECT_EQ(d.to_string(), "command line: error: --set seed=" + std::string(bad) +
                                 ": expected a whole number from 0 to 18446744073709551615\n")
        << "'" << bad << "'";
  }
}

TEST(SeedParam, GivingItTwiceIsAnError) {
  LoadOptions both = set_seed("3");
  both.seed = 5;
  Diagnostics d;
  (void)load(kWithSeed, both, d);
  EXPECT_EQ(d.to_string(), "command line: error: --seed 5 and --set seed=3: give the seed once\n");
}

TEST(SeedParam, ABadValueInTheFileIsNamedWhereItStands) {
  Diagnostics d;
  (void)load("graph: g\nparams:\n  seed: -1\nnodes: []\n", {}, d);
  EXPECT_EQ(d.to_string(), "g.yaml:3:3: error: param 'seed': expected a whole number from 0 to "
                           "18446744073709551615, got -1\n");
}

// A graph without the param has no `--set seed`; `--seed` still seeds it.
TEST(SeedParam, OnlyAGraphThatDeclaresItTakesSetSeed) {
  Diagnostics d;
  (void)load("graph: g\nnodes: []\n", set_seed("3"), d);
  EXPECT_NE(d.to_string().find("--set seed=3: the graph has no param 'seed'"), std::string::npos) << d.to_string();
  LoadOptions flag;
  flag.seed = 3;
  Diagnostics ok;
  EXPECT_EQ(load("graph: g\nnodes: []\n", flag, ok).seed, 3u);
  EXPECT_TRUE(ok.ok());
}

TEST(SeedParam, ParseSeedTakesDecimalDigitsOnly) {
  EXPECT_EQ(parse_seed("0"), 0u);
  EXPECT_EQ(parse_seed("18446744073709551615"), UINT64_MAX);
  for (const char* bad : {"", "-1", "+1", "1e3", "0x1", "1 ", "18446744073709551616"})
    EXPECT_FALSE(parse_seed(bad)) << "'" << bad << "'";
}

}  // namespace
}  // namespace grounded
