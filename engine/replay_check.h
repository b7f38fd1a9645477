// Checks a source node's recording on replay (DESIGN.md "Record / replay"; issue 6).
//
// A replay replaces every source node by the packets the log recorded for it. A node type whose
// recording can be checked registers a ReplayChecker (GROUNDED_REGISTER_REPLAY_CHECK): the
// replay then calls it once per node of that type, before the graph runs, with the node's
// params as the replaying graph has them and the node's recorded packets. hal.Session's checker
// runs the session's protocol and behaviours again against the `replay` robot binding and
// compares every motion command with the recorded ones (hal/session/robot_transcript.h).
//
// What a caller may rely on: checkers run on the caller's thread, one at a time, in graph
// order; the registry is filled by static initialisers (like the node registry) and only read
// while graphs run.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/graph_validate.h"
#include "engine/packet.h"
#include "engine/payload_type.h"
#include "engine/status.h"

namespace grounded {

struct ReplayCheckInput {
  const ValidatedGraph* graph = nullptr;
  int node = -1;                  // index into graph->nodes
  std::string log_path;
  const nlohmann::json* log_header = nullptr;
  // The node's recorded outputs: contract output name -> packets in recorded order (outputs the
  // log does not hold are absent).
  std::map<std::string, std::vector<Packet>> recorded;
  bool log_truncated = false;     // the log was cut (the recording process died)
  uint64_t truncated_at = 0;      // where
  // Helpers with the semantics a running node would see.
  uint64_t node_seed = 0;                 // Context::seed()
  std::filesystem::path graph_dir;        // Context::input_path's base
};

struct ReplayCheckResult {
  bool compared = false;  // false: nothing to compare (e.g. the log holds no commands)
  bool matched = false;
  std::string message;    // one line for the user: what matched, or the first divergence
  nlohmann::json report = nlohmann::json::object();  // for results.json provenance
};

// An Error is a failure to check (a corrupt recording, a bad param), not a divergence.
using ReplayChecker = std::function<Expected<ReplayCheckResult>(const ReplayCheckInput&)>;

void register_replay_checker(std::string node_type, ReplayChecker checker);
const ReplayChecker* find_replay_checker(std::string_view node_type);

namespace detail {
struct ReplayCheckRegistrar {
  ReplayCheckRegistrar(std::string node_type, ReplayChecker checker) {
    register_replay_checker(std::move(node_type), std::move(checker));
  }
};
}  // namespace detail

}  // namespace grounded

#define GROUNDED_REGISTER_REPLAY_CHECK(type_name, checker)                                                 \
  static const ::grounded::detail::ReplayCheckRegistrar GROUNDED_CONCAT_(grounded_replay_check_, __COUNTER__){ \
      type_name, checker}
