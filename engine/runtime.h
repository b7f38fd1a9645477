// Internal: the scheduler's per-node state behind a Context. Not installed.
#pragma once

#include <atomic>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "engine/graph_validate.h"
#include "engine/node.h"
#include "engine/progress_display.h"
#include "engine/thread_pool.h"

namespace grounded::detail {

struct RunShared {
  const ValidatedGraph* graph = nullptr;
  ThreadPool* pool = nullptr;
  std::filesystem::path output_dir;
  std::filesystem::path graph_dir;
  ProgressDisplay* progress = nullptr;  // RunOptions::progress
  bool node_cpu = false;  // RunOptions::node_cpu
};

struct NodeRuntime {
  const NodeInstance* inst = nullptr;
  int index = -1;
  RunShared* shared = nullptr;
  std::unique_ptr<Node> node;

  std::vector<std::deque<Packet>> queues;  // per input port
  std::vector<Packet> current;             // per input port, at current_ts (or empty)
  Timestamp current_ts = kTimestampMin;
  enum class Phase { Open, Process, Source, Close } phase = Phase::Open;

  std::vector<std::vector<Packet>> pending;  // per output port, emitted by the running task
  std::vector<Timestamp> next_free;          // per output port: earliest allowed next timestamp

  bool stopped = false;  // sources: no more packets
  bool closed = false;
  nlohmann::json result;
  uint64_t seed = 0;
  std::mt19937_64 rng;
  std::optional<Error> error;  // a contract violation seen inside the task
  int idle_source_steps = 0;
  double simulated_s = 0;  // what the node simulated (Context::add_simulated_seconds)
  // CPU nanoseconds that the node's parallel_for chunks used on threads other than the one
  // running its task; the scheduler adds them to the task's own CPU time and resets them.
  struct HelperCpu {  // an atomic the vector of runtimes can move while the run is built
    std::atomic<long long> ns{0};
    HelperCpu() = default;
    HelperCpu(HelperCpu&& o) noexcept : ns(o.ns.load()) {}
  } helper_cpu;
};

}  // namespace grounded::detail
