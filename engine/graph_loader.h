// Loading a graph file: YAML -> GraphSpec. Reports every problem it can find
// in one pass (syntax, unknown keys, includes, foreach, ${var}, --set) into
// Diagnostics; validation of node types, ports and params is a later pass
// (graph_validate.h).
//
// File format (docs/graph-format.md has the full reference):
//   graph: name                      description: text
//   params: {name: value, ...}       # overridable with --set, used as ${name}
//   hal: {binding: sim, ...}
//   nodes:
//     - id: a                        # a node
//       type: family.Type
//       params: {...}
//       inputs: {port: stream}
//       outputs: {port: stream}
//     - include: sub.yaml            # a sub-graph's `nodes:`, relative path
//       with: {var: value}
//     - foreach: {b: [x, y], m: "${list}"}  # cartesian product, in key order
//       nodes: [...]                 # or include: file
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/graph_spec.h"

namespace grounded {

struct LoadOptions {
  // --set name=value, in command-line order; values are parsed as YAML scalars.
  std::vector<std::pair<std::string, std::string>> overrides;
  // --seed; also sets the graph param `seed` if it has one (then --set seed=S does the same,
  // and giving both is an error).
  std::optional<uint64_t> seed;
  // `grounded run --hal BINDING`: replaces the `binding` of the graph's `hal:` section (the graph
  // says what it runs on; the command line may run it elsewhere, e.g. wam:emulated).
  std::optional<std::string> hal_binding;
};

// A seed as the command line gives it (--seed S, --set seed=S): decimal digits only, a whole
// number from 0 to 2^64-1; nullopt for anything else (a sign, spaces, hex, out of range).
std::optional<uint64_t> parse_seed(const std::string& text);
// What parse_seed accepts, for error messages.
inline constexpr const char* kSeedRange = "a whole number from 0 to 18446744073709551615";

GraphSpec load_graph_file(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics);
GraphSpec load_graph_text(const std::string& text, const std::string& file_name, const LoadOptions& options,
                          Diagnostics& diagnostics);

}  // namespace grounded
