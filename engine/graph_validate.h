// Validation of an expanded graph, as ordered passes that each append errors
// (so one run reports every problem):
//   resolve_node_types -> check_unique_ids -> check_params -> resolve_streams -> run_params_checks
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
  int port = -1;  // producer: index into the contract's outputs; consumer: the node's input slot
  std::shared_ptr<const WireFilter> filter;  // consumer: packets it may see (null = all)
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
  // Input slots: slot p < contract.inputs().size() is contract input p (its first stream, -1 =
  // unwired); the further streams of `many` inputs take the slots after those.
  std::vector<int> input_streams;                     // per slot: stream index, -1 = unwired
  std::vector<int> slot_port;                         // per slot: contract input index
  std::vector<std::vector<int>> port_slots;           // per contract input: its wired slots in order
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
