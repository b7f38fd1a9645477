// diff_json / diff_results: what `grounded diff` reports between two runs' results.
#include "engine/results_diff.h"

#include <gtest/gtest.h>

namespace grounded {
namespace {

using nlohmann::json;

std::string describe(const std::vector<ResultDifference>& found) {
  std::string out;
  for (const auto& d : found) out += d.path + ": " + d.first + " vs " + d.second + " (" + d.why + ")\n";
  return out;
}

TEST(ResultsDiff, TheSameDocumentHasNoDifferences) {
  const json r = json::parse(R"({"graph": "g", "results": {"x": {"values": [[1.5, 2], [3, 4]]}, "n": 3}})");
  EXPECT_TRUE(diff_json(r, r).empty());
}

TEST(ResultsDiff, NamesEachDifferenceByItsPathInDocumentOrder) {
  const json a = json::parse(R"({"summary": {"combinations": {"drop_block/audio": {"clusters": [1, 2, 3]}},
                                  "novel_correct": 28, "method": "MCLA"}})");
  const json b = json::parse(R"({"summary": {"combinations": {"drop_block/audio": {"clusters": [1, 2, 4]}},
                                  "novel_correct": 29, "method": "CSPA"}})");
  EXPECT_EQ(describe(diff_json(a, b)),
            "summary.combinations[\"drop_block/audio\"].clusters[2]: 3 vs 4 (value)\n"
            "summary.method: \"MCLA\" vs \"CSPA\" (value)\n"
            "summary.novel_correct: 28 vs 29 (value)\n");
}

TEST(ResultsDiff, KeysInOneOnlyAndTypesThatDifferAreReported) {
  const json a = json::parse(R"({"results": {"kept": 1, "gone": {"a": 1}, "kind": 2}})");
  const json b = json::parse(R"({"results": {"kept": 1, "kind": "2", "new": [true]}, "error": "node 'x': failed"})");
  EXPECT_EQ(describe(diff_json(a, b)),
            "results.gone: {\"a\":1} vs (absent) (absent)\n"
            "results.kind: 2 vs \"2\" (type)\n"
            "results.new: (absent) vs [true] (absent)\n"
            "error: (absent) vs \"node 'x': failed\" (absent)\n");
}

TEST(ResultsDiff, AnArrayOfAnotherLengthIsSaidOnceThenItsCommonElementsCompared) {
  const json a = json::parse(R"({"items": ["a", "b", "c"]})");
  const json b = json::parse(R"({"items": ["a", "x"]})");
  EXPECT_EQ(describe(diff_json(a, b)),
            "items: 3 elements vs 2 elements (length)\n"
            "items[1]: \"b\" vs \"x\" (value)\n");
  EXPECT_EQ(describe(diff_json(json::array({1}), json::array())), "(top): 1 elements vs 0 elements (length)\n");
}

TEST(ResultsDiff, FloatsWithinTheToleranceAreTheSameAndWholeNumbersAreAlwaysExact) {
  const json a = json::parse(R"({"ig": 0.75, "k": 100, "zero": 0.0})");
  const json b = json::parse(R"({"ig": 0.7500001, "k": 101, "zero": 1e-12})");
  // By default, exactly.
  EXPECT_EQ(describe(diff_json(a, b)),
            "ig: 0.75 vs 0.7500001 (value)\nk: 100 vs 101 (value)\nzero: 0.0 vs 1e-12 (value)\n");
  // A relative tolerance of 1e-6 covers the IG, not the zero; an absolute one covers the zero.
  EXPECT_EQ(describe(diff_json(a, b, {1e-6, 0})), "k: 100 vs 101 (value)\nzero: 0.0 vs 1e-12 (tolerance)\n");
  EXPECT_EQ(describe(diff_json(a, b, {1e-6, 1e-9})), "k: 100 vs 101 (value)\n");
  // A tolerance just short of the difference still reports it.
  EXPECT_EQ(describe(diff_json(json{{"ig", 1.0}}, json{{"ig", 1.1}}, {0.05, 0})), "ig: 1.0 vs 1.1 (tolerance)\n");
  // A whole number and a float of the same value are the same number.
  EXPECT_TRUE(diff_json(json{{"x", 2}}, json{{"x", 2.0}}).empty());
  EXPECT_TRUE(diff_json(json{{"x", 2u}}, json{{"x", 2}}).empty());
}

TEST(ResultsDiff, StopsAtTheLimitAndSaysWhetherThereWereMore) {
  const json a = json::parse(R"({"v": [1, 2, 3]})"), b = json::parse(R"({"v": [4, 5, 6]})");
  bool more = false;
  EXPECT_EQ(diff_json(a, b, {}, 2, &more).size(), 2u);
  EXPECT_TRUE(more);
  EXPECT_EQ(diff_json(a, b, {}, 3, &more).size(), 3u);
  EXPECT_FALSE(more);
  EXPECT_EQ(diff_json(a, b, {}, 0, &more).size(), 3u);
  EXPECT_FALSE(more);
}

TEST(ResultsDiff, LongValuesAreShortenedToALine) {
  const json a = json{{"text", std::string(500, 'a')}}, b = json{{"text", "b"}};
  const auto found = diff_json(a, b);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first.size(), 72u);
  EXPECT_EQ(found[0].first.substr(69), "...");
  EXPECT_EQ(found[0].second, "\"b\"");
}

TEST(ResultsDiff, KeysThatAreNotIdentifiersAreQuoted) {
  EXPECT_EQ(path_with_key("", "summary"), "summary");
  EXPECT_EQ(path_with_key("summary", "novel_total"), "summary.novel_total");
  EXPECT_EQ(path_with_key("s", "big_red_bucket/flipped"), "s[\"big_red_bucket/flipped\"]");
  EXPECT_EQ(path_with_key("s", "a.b"), "s[\"a.b\"]");
  EXPECT_EQ(path_with_key("s", "2nd"), "s[\"2nd\"]");
  EXPECT_EQ(path_with_key("s", "say \"hi\""), "s[\"say \\\"hi\\\"\"]");
  EXPECT_EQ(path_with_key("", ""), "[\"\"]");
  EXPECT_EQ(path_with_index("s.v", 7), "s.v[7]");
}

TEST(ResultsDiff, ProvenanceIsNeverCompared) {
  const json a = json::parse(R"({"graph": "g", "results": {"n": 1}, "provenance": {"wall_s": 1.2, "host": "a"}})");
  const json b = json::parse(R"({"graph": "g", "results": {"n": 1}, "provenance": {"wall_s": 9.9}})");
  EXPECT_TRUE(diff_results(a, b).empty());
  const json c = json::parse(R"({"graph": "g", "results": {"n": 2}})");
  EXPECT_EQ(describe(diff_results(a, c)), "results.n: 1 vs 2 (value)\n");
}

TEST(ResultsDiff, OnlyThePartsAskedForAreCompared) {
  const json a = json::parse(R"({"summary": {"novel_correct": 28, "combinations": {"flip/audio": {"clusters": 2}}},
                                 "results": {"x": [1, 2]}})");
  const json b = json::parse(R"({"summary": {"novel_correct": 29, "combinations": {"flip/audio": {"clusters": 3}}},
                                 "results": {"x": [1, 5]}})");
  EXPECT_EQ(describe(diff_results(a, b, {}, 0, nullptr, {"summary.combinations[\"flip/audio\"]"})),
            "summary.combinations[\"flip/audio\"].clusters: 2 vs 3 (value)\n");
  EXPECT_EQ(describe(diff_results(a, b, {}, 0, nullptr, {"results.x[1]", "summary.novel_correct"})),
            "results.x[1]: 2 vs 5 (value)\nsummary.novel_correct: 28 vs 29 (value)\n");
  EXPECT_TRUE(diff_results(a, b, {}, 0, nullptr, {"results.x[0]"}).empty());
  // A part in one run only is one difference; one in neither is a mistyped path, an error.
  const json c = json::parse(R"({"summary": {}})");
  EXPECT_EQ(describe(diff_results(a, c, {}, 0, nullptr, {"summary.novel_correct"})),
            "summary.novel_correct: 28 vs (absent) (absent)\n");
  EXPECT_THROW(diff_results(a, c, {}, 0, nullptr, {"summary.gone"}), std::invalid_argument);
  // The limit holds across the parts.
  bool more = false;
  EXPECT_EQ(diff_results(a, b, {}, 1, &more, {"results", "summary"}).size(), 1u);
  EXPECT_TRUE(more);
  EXPECT_THROW(diff_results(a, b, {}, 0, nullptr, {"summary..x"}), std::invalid_argument);
}

TEST(ResultsDiff, PathsParseAsTheyArePrinted) {
  EXPECT_EQ(parse_result_path("summary")->to_string(), "/summary");
  EXPECT_EQ(parse_result_path("summary.unified.k")->to_string(), "/summary/unified/k");
  EXPECT_EQ(parse_result_path("s[\"drop_block/audio\"].clusters[12]")->to_string(), "/s/drop_block~1audio/clusters/12");
  EXPECT_EQ(parse_result_path("[\"a~b\"]")->to_string(), "/a~0b");
  EXPECT_EQ(parse_result_path("s[\"say \\\"hi\\\"]\"]")->to_string(), "/s/say \"hi\"]");
  // Every path the diff prints reads back to where it points.
  const std::string printed = path_with_index(path_with_key(path_with_key("", "s"), "x.y/z"), 3);
  EXPECT_EQ(parse_result_path(printed)->to_string(), "/s/x.y~1z/3");
  for (const char* bad :
       {"", ".a", "a.", "a..b", "1a", "a[", "a[]", "a[x]", "a[-1]", "a[\"b\"", "a[\"b]", "a b", "a.[0]"})
    EXPECT_FALSE(parse_result_path(bad)) << bad;
}

}  // namespace
}  // namespace grounded
