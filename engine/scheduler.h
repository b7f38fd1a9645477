// Running a validated graph.
//
// Ordering guarantee: the run proceeds in rounds. Each round's set of tasks
// (a node processing one timestamp, a source producing, a node closing) is a
// function of the streams' contents alone; the tasks of a round may run on
// several threads, and their outputs are committed afterwards in node order.
// Every observable effect (stream contents, record order, results) is thus
// ordered by (round, node order, port), never by which thread finished
// first, so a run is bit-identical on any thread count.
//
// Readiness: a node runs at timestamp t when t is the earliest packet queued
// on any of its inputs and every other open input has advanced past t (its
// next packet, if any, is later). After a node processes t its outputs are
// known to carry nothing earlier than t+1. Sources are throttled while any
// queue they feed holds `queue_capacity` packets (back-pressure), unless
// nothing else can run.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/graph_validate.h"
#include "engine/node.h"
#include "engine/progress_display.h"
#include "engine/status.h"

namespace grounded {

struct RunOptions {
  int threads = 1;
  size_t queue_capacity = 16;
  std::filesystem::path output_dir = ".";  // exists; nodes write files under it
  ProgressDisplay* progress = nullptr;     // notes and statuses for the user (null: none)
  // Measure each node call's CPU time (NodeStats::cpu_seconds). Off by default: a thread's CPU
  // clock is a system call (about 1.9 us a read on the development VM, against ~130 ns for a
  // whole packet hop through the graph), two per call.
  bool node_cpu = false;
  // Replaces the node with this id by another implementation with the same
  // outputs (replay sources).
  std::map<std::string, std::function<std::unique_ptr<Node>()>> node_overrides;
  // Sees every packet committed to a stream, in the deterministic order.
  std::function<Status(int stream, const Packet&)> observer;
  // Set (e.g. by a SIGINT handler) to end the run early but cleanly: every source is stopped,
  // what they emitted flows through the graph, every node closes and results are written.
  const std::atomic<bool>* interrupt = nullptr;
};

struct NodeStats {
  uint64_t calls = 0;
  double seconds = 0;      // wall time inside open/process/close (not deterministic)
  double cpu_seconds = 0;  // with RunOptions::node_cpu, CPU time of those calls: the calling thread's,
                           // and its parallel_for chunks' on other threads (engine/cpu_time.h)
};

struct RunReport {
  nlohmann::json results = nlohmann::json::object();  // node id -> what the node stored
  std::vector<uint64_t> packets_per_stream;
  std::vector<NodeStats> node_stats;  // per node, graph order
  uint64_t rounds = 0;
  double simulated_s = 0;
  bool interrupted = false;  // RunOptions::interrupt stopped the sources  // sum of the nodes' Context::add_simulated_seconds
};

// Runs the graph to completion. On a node failure or a stall the run stops
// and the error names the node, the packet timestamp and, for a stall, which
// inputs wait on what; `report` holds what was produced until then.
Status run_graph(const ValidatedGraph& graph, const RunOptions& options, RunReport& report);

// Seed of a node's generator from (graph seed, node id): a stable 64-bit mix
// (FNV-1a of the id, then SplitMix64 with the graph seed).
uint64_t node_seed(uint64_t graph_seed, const std::string& node_id);

}  // namespace grounded
