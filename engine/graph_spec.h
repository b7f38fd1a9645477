// A graph after loading and expansion (includes inlined, foreach unrolled,
// ${var} substituted) but before validation. Every field remembers where in
// which file it came from, so validation errors can point at it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/metadata.h"
#include "engine/status.h"

namespace grounded {

struct ParamEntry {
  std::string name;
  nlohmann::json value;
  SourceLocation where;
  bool broken = false;  // its ${var} substitution failed (already reported)
};

// `where:` of an input wire: the consumer sees only packets whose metadata matches every field
// (object, trial, behaviour, block, modality), each against one value or any of a list.
struct WireFilter {
  std::vector<std::pair<std::string, std::vector<std::string>>> fields;
  bool matches(const Metadata* meta) const;
  nlohmann::json to_json() const;
};

struct Wire {
  std::string port;
  std::string stream;  // may hold `*` patterns until validation (inputs of `many` ports)
  SourceLocation where;
  std::shared_ptr<const WireFilter> filter;  // inputs only; null = every packet
};

struct NodeSpec {
  std::string id;
  std::string type;
  SourceLocation where;       // the node's mapping
  SourceLocation id_where;    // its `id:` value
  SourceLocation type_where;  // its `type:` value
  std::vector<ParamEntry> params;
  std::vector<Wire> inputs;
  std::vector<Wire> outputs;
};

struct GraphSpec {
  std::string name;
  std::string description;
  std::string file;  // path as given
  std::string text;  // the main file's text, for provenance
  nlohmann::json params = nlohmann::json::object();  // graph params after --set
  nlohmann::json hal = nlohmann::json::object();
  uint64_t seed = 0;
  std::vector<NodeSpec> nodes;

  // The expanded graph as JSON (what actually ran; stored in logs).
  nlohmann::json expanded() const;
  // The folder relative file params are read from: the graph file's own ("." for a bare name).
  std::filesystem::path dir() const;
};

// Errors found while loading or validating, in the order found.
class Diagnostics {
 public:
  // The same message at the same place is kept once (a sub-graph included n times fails n times).
  void add(std::string message, SourceLocation where = {});
  bool ok() const { return errors_.empty(); }
  const std::vector<Error>& errors() const { return errors_; }
  std::string to_string() const;  // one error per line

 private:
  std::vector<Error> errors_;
};

}  // namespace grounded
