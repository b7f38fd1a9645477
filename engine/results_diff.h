// What differs between two runs' results.json, for tests that pin a graph's results: the same
// graph, seed and inputs must give the same results on any thread count, on replay of a recorded
// session and on the next commit (`grounded diff`, docs/testing.md). Provenance (wall times, host,
// versions) differs between any two runs and is never compared.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grounded {

// How far two numbers may be apart and still count as the same: |a - b| <= absolute + relative *
// max(|a|, |b|). The default, zero, asks for the same value (what a rerun on this machine gives;
// another CPU or libm may move the last bits of a float, and a tolerance allows for that).
// Numbers stored as integers are always compared exactly: they are labels, category numbers and
// most counts.
struct DiffTolerance {
  double relative = 0;
  double absolute = 0;
};

struct ResultDifference {
  std::string path;    // where, as `summary.combinations["drop_block/audio"].clusters[3]`
  std::string first;   // the first run's value as JSON text (shortened), or "(absent)"
  std::string second;  // the second run's
  // What differs: "value", "tolerance" (numbers further apart than it allows), "type" (a number
  // and a string, say), "length" (of an array; first and second then say "N elements") or
  // "absent" (a key in one of the two only).
  std::string why;
};

// Every difference between `first` and `second`, in document order: objects key by key (keys in
// one only are reported once), arrays element by element over their common length (a length that
// differs is reported first), numbers within `tolerance`, anything else by equality. Stops after
// `limit` differences (0: no limit); `*more` (if given) is set to whether it stopped early.
std::vector<ResultDifference> diff_json(const nlohmann::json& first, const nlohmann::json& second,
                                        const DiffTolerance& tolerance = {}, std::size_t limit = 0,
                                        bool* more = nullptr);

// As diff_json on two results.json objects without their provenance; with `only` (paths in the
// notation below), on those parts alone, each reported by its full path. A part that one run
// lacks is one "absent" difference; one that neither has, or a path that is not one, throws
// std::invalid_argument.
std::vector<ResultDifference> diff_results(const nlohmann::json& first, const nlohmann::json& second,
                                           const DiffTolerance& tolerance = {}, std::size_t limit = 0,
                                           bool* more = nullptr, const std::vector<std::string>& only = {});

// The path notation of ResultDifference::path for one more step: `.name` for a key that is a C
// identifier, `["key"]` (JSON-escaped) for any other, `[i]` for an array index.
std::string path_with_key(const std::string& path, const std::string& key);
std::string path_with_index(const std::string& path, std::size_t index);

// A path in that notation (`summary.unified`, `results.x["a/b"][0]`) as a JSON pointer; nullopt
// if it is not one.
std::optional<nlohmann::json::json_pointer> parse_result_path(const std::string& path);

}  // namespace grounded
