// A graph after loading and expansion (includes inlined, foreach unrolled,
// ${var} substituted) but before validation. Every field remembers where in
// which file it came from, so validation errors can point at it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/status.h"

namespace grounded {

struct ParamEntry {
  std::string name;
  nlohmann::json value;
  SourceLocation where;
  bool broken = false;  // its ${var} substitution failed (already reported)
};

struct Wire {
  std::string port;
  std::string stream;
  SourceLocation where;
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
};

// Errors found while loading or validating, in the order found.
class Diagnostics {
 public:
  void add(std::string message, SourceLocation where = {}) { errors_.emplace_back(std::move(message), std::move(where)); }
  bool ok() const { return errors_.empty(); }
  const std::vector<Error>& errors() const { return errors_; }
  std::string to_string() const;  // one error per line

 private:
  std::vector<Error> errors_;
};

}  // namespace grounded
