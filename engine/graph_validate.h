// Validation of an expanded graph, as ordered passes that each append errors
// (so one run reports every problem):
//   resolve_node_types -> check_unique_ids -> check_params -> resolve_streams
//   -> check_inputs_fed -> check_types -> check_ground_truth -> sort_topologically
// The result holds nodes in a topological order (ties broken by file order),
// which is the order the scheduler uses for everything observable.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/graph_spec.h"
#include "engine/payload_type.h"
#include "engine/registry.h"

namespace grounded {

struct StreamEnd {
  int node = -1;  // index into ValidatedGraph::nodes
  int port = -1;  // index into the contract's inputs or outputs
};

struct StreamInfo {
  std::string name;
  const PayloadType* type = nullptr;
  StreamEnd producer;
  std::vector<StreamEnd> consumers;
};

struct NodeInstance {
  NodeSpec spec;
  const NodeType* type = nullptr;
  nlohmann::json params = nlohmann::json::object();  // every declared param, defaults filled
  std::vector<int> input_streams;                     // per contract input; -1 = unwired
  std::vector<int> output_streams;                    // per contract output; -1 = unwired
};

struct ValidatedGraph {
  GraphSpec spec;
  std::vector<NodeInstance> nodes;  // topological order
  std::vector<StreamInfo> streams;

  int find_node(const std::string& id) const;
  int find_stream(const std::string& name) const;
};

// Validates `spec`; on errors the returned graph is incomplete and must not run.
ValidatedGraph validate_graph(GraphSpec spec, Diagnostics& diagnostics);

// Checks one param value against its spec; returns "" or the reason.
std::string check_param_value(const ParamSpec& spec, const nlohmann::json& value);

}  // namespace grounded
