// Running a graph file the way `grounded run` and `grounded replay` do:
// load + validate, optionally record streams to a log or replace the graph's
// sources with a recorded log, run, and write DIR/results.json.
//
// results.json = {"graph": name, "results": {node id: ...},
//                 "provenance": {graph_text, params, seed, git, versions, host,
//                                started, wall_s, threads, ...}}
// Everything outside "provenance" is deterministic: the same graph, seed and
// inputs give the same bytes on any thread count, and a replay of a recorded
// run gives the same bytes as the run that recorded it. results.json is
// written even when the run fails (with "error"), so nothing produced before
// the failure is lost.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/graph_loader.h"
#include "engine/graph_validate.h"
#include "engine/scheduler.h"

namespace grounded {

struct RunRequest {
  std::string graph_path;
  LoadOptions load;
  int threads = 1;
  std::filesystem::path output_dir;  // empty: runs/<graph>-<UTC time>/
  std::optional<std::string> record_path;
  std::vector<std::string> record_streams;  // empty: every stream whose type is serialisable
  std::optional<std::string> replay_path;   // sources replaced by this log
  // On replay, a source node with a replay check (engine/replay_check.h: hal.Session compares
  // the motion commands its behaviours issue with the recorded ones) that finds a divergence,
  // or nothing to compare, fails the run before it starts; true makes that a warning (the
  // replay then runs on the recorded streams). Either way provenance.replay_commands says.
  bool allow_divergence = false;
  ProgressDisplay* progress = nullptr;  // RunOptions::progress
  bool node_cpu = false;  // RunOptions::node_cpu (grounded run --profile)
  std::vector<std::string> command_line;  // for provenance
  const std::atomic<bool>* interrupt = nullptr;  // RunOptions::interrupt
};

struct RunOutcome {
  Diagnostics diagnostics;  // load/validation errors (the run did not start)
  Status status;            // the run's own failure, if any
  std::filesystem::path output_dir;
  nlohmann::json results_json;
  bool ok() const { return diagnostics.ok() && status.is_ok(); }
};

// Loads and validates only (grounded validate / dot / tests).
ValidatedGraph load_and_validate(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics);

RunOutcome run_graph_file(const RunRequest& request);

// Graphviz DOT of a validated graph: nodes labelled id + type, edges stream + type.
std::string graph_to_dot(const ValidatedGraph& graph);

// The deterministic part of a results.json text (everything but provenance),
// for comparisons in tests and tools.
nlohmann::json strip_provenance(const nlohmann::json& results);

}  // namespace grounded
