#include "engine/scheduler.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "engine/cpu_time.h"
#include "engine/runtime.h"

namespace grounded {

using detail::NodeRuntime;

uint64_t node_seed(uint64_t graph_seed, const std::string& node_id) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : node_id) h = (h ^ c) * 1099511628211ull;
  uint64_t z = graph_seed + 0x9e3779b97f4a7c15ull * (h | 1);  // SplitMix64
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

namespace {

constexpr int kMaxIdleSourceSteps = 100000;

struct StreamState {
  Timestamp bound = kTimestampMin;  // the next packet, if any, is at or after this
  bool closed = false;
};

enum class TaskKind { Process, Source, Close };
struct Task {
  Task(int n, TaskKind k, Timestamp t = 0) : node(n), kind(k), ts(t) {}
  int node;
  TaskKind kind;
  Timestamp ts;
  Status status;
  double seconds = 0;
  double cpu_seconds = 0;
};

class Run {
 public:
  Run(const ValidatedGraph& g, const RunOptions& o, RunReport& r) : graph_(g), options_(o), report_(r), pool_(o.threads) {
    shared_.graph = &g;
    shared_.pool = &pool_;
    shared_.output_dir = o.output_dir;
    shared_.graph_dir = g.spec.dir();
    shared_.progress = o.progress;
    shared_.node_cpu = o.node_cpu;
    streams_.resize(g.streams.size());
    report_.packets_per_stream.assign(g.streams.size(), 0);
    report_.node_stats.assign(g.nodes.size(), {});
    nodes_.resize(g.nodes.size());
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      const NodeInstance& inst = g.nodes[i];
      NodeRuntime& rt = nodes_[i];
      rt.inst = &inst;
      rt.index = int(i);
      rt.shared = &shared_;
      const auto ov = o.node_overrides.find(inst.spec.id);
      rt.node = ov != o.node_overrides.end() ? ov->second() : inst.type->create();
      rt.queues.resize(inst.input_streams.size());
      rt.current.resize(inst.input_streams.size());
      rt.pending.resize(inst.output_streams.size());
      rt.next_free.assign(inst.output_streams.size(), kTimestampMin);
      rt.seed = node_seed(g.spec.seed, inst.spec.id);
      rt.rng.seed(rt.seed);
      rt.result = nullptr;
    }
  }

  Status execute() {
    if (options_.progress) show_progress(false);  // at once: the line shows the run has begun
    for (auto& rt : nodes_) {
      Task t(rt.index, TaskKind::Source);
      rt.phase = NodeRuntime::Phase::Open;
      GROUNDED_RETURN_IF_ERROR(guarded(rt, t, [&](Context& ctx) { return rt.node->open(ctx); }, "open"));
      report_.node_stats[size_t(rt.index)].seconds += t.seconds;  // its time, not a call
      report_.node_stats[size_t(rt.index)].cpu_seconds += t.cpu_seconds;
    }
    while (true) {
      std::vector<Task> tasks = plan_round();
      if (tasks.empty()) {
        if (all_closed()) break;
        return stall_report();
      }
      ++report_.rounds;
      pool_.run(tasks.size(), [&](size_t k) { run_task(tasks[k]); });
      for (auto& t : tasks) GROUNDED_RETURN_IF_ERROR(commit(t));
      if (options_.progress) show_progress(false);
    }
    if (options_.progress) show_progress(true);
    collect_results();
    return {};
  }

  // The scheduler's own status (wall time here is display, not data): nodes done, packets,
  // rounds, elapsed; at the end, a note. Paced here too, so that a round of microseconds does
  // not count packets for nothing.
  void show_progress(bool final) {
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_progress_ < std::chrono::milliseconds(500)) return;
    last_progress_ = now;
    uint64_t packets = 0;
    for (auto n : report_.packets_per_stream) packets += n;
    size_t closed = 0;
    for (const auto& rt : nodes_) closed += rt.closed ? 1 : 0;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    char line[160];
    if (final) {
      std::snprintf(line, sizeof line, "%zu/%zu nodes done, %llu packets, %llu rounds, %.1f s", closed, nodes_.size(),
                    (unsigned long long)packets, (unsigned long long)report_.rounds, elapsed);
      options_.progress->status(kSource, "");
      options_.progress->note(kSource, line);
    } else {
      std::snprintf(line, sizeof line, "%zu/%zu nodes done, %.1f s", closed, nodes_.size(), elapsed);
      options_.progress->status(kSource, line);
    }
  }
  static constexpr std::string_view kSource = "grounded";

  void collect_results() {
    report_.simulated_s = 0;
    for (const auto& rt : nodes_) {
      if (!rt.result.is_null()) report_.results[rt.inst->spec.id] = rt.result;
      report_.simulated_s += rt.simulated_s;
    }
  }

 private:
  bool all_closed() const {
    for (const auto& rt : nodes_)
      if (!rt.closed) return false;
    return true;
  }

  bool throttled(const NodeRuntime& rt) const {
    for (int s : rt.inst->output_streams) {
      if (s < 0) continue;
      for (const auto& c : graph_.streams[s].consumers)
        if (nodes_[c.node].queues[c.port].size() >= options_.queue_capacity) return true;
    }
    return false;
  }

  // The earliest timestamp this node can process now, if any.
  std::optional<Timestamp> ready_time(const NodeRuntime& rt) const {
    std::optional<Timestamp> earliest;
    for (const auto& q : rt.queues)
      if (!q.empty() && (!earliest || q.front().timestamp() < *earliest)) earliest = q.front().timestamp();
    if (!earliest) return std::nullopt;
    for (size_t p = 0; p < rt.queues.size(); ++p) {
      if (!rt.queues[p].empty()) continue;
      const int s = rt.inst->input_streams[p];
      if (s < 0) continue;
      if (!streams_[s].closed && streams_[s].bound <= *earliest) return std::nullopt;
    }
    return earliest;
  }

  bool inputs_exhausted(const NodeRuntime& rt) const {
    for (size_t p = 0; p < rt.queues.size(); ++p) {
      if (!rt.queues[p].empty()) return false;
      const int s = rt.inst->input_streams[p];
      if (s >= 0 && !streams_[s].closed) return false;
    }
    return true;
  }

  std::vector<Task> plan_round() {
    std::vector<Task> tasks;
    std::vector<int> waiting_sources;
    const bool interrupted = options_.interrupt && options_.interrupt->load();
    for (auto& rt : nodes_) {
      if (rt.closed) continue;
      if (rt.inst->type->contract.is_source()) {
        if (interrupted && !rt.stopped) rt.stopped = true, report_.interrupted = true;
        if (rt.stopped)
          tasks.emplace_back(rt.index, TaskKind::Close);
        else if (!throttled(rt))
          tasks.emplace_back(rt.index, TaskKind::Source);
        else
          waiting_sources.push_back(rt.index);
        continue;
      }
      if (const auto t = ready_time(rt))
        tasks.emplace_back(rt.index, TaskKind::Process, *t);
      else if (inputs_exhausted(rt))
        tasks.emplace_back(rt.index, TaskKind::Close);
    }
    // Back-pressure must not deadlock: with nothing else to do, throttled
    // sources run anyway.
    if (tasks.empty())
      for (int i : waiting_sources) tasks.emplace_back(i, TaskKind::Source);
    // Pop the inputs of process tasks now, on one thread, in node order.
    for (auto& t : tasks) {
      if (t.kind != TaskKind::Process) continue;
      NodeRuntime& rt = nodes_[t.node];
      rt.current_ts = t.ts;
      for (size_t p = 0; p < rt.queues.size(); ++p) {
        if (!rt.queues[p].empty() && rt.queues[p].front().timestamp() == t.ts) {
          rt.current[p] = std::move(rt.queues[p].front());
          rt.queues[p].pop_front();
        } else {
          rt.current[p] = Packet();
        }
      }
    }
    return tasks;
  }

  template <class F>
  Status guarded(NodeRuntime& rt, Task& t, F&& call, const char* what) {
    Context ctx(&rt);
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = options_.node_cpu ? thread_cpu_seconds() : 0.0;
    Status s;
    try {
      s = call(ctx);
    } catch (const std::exception& e) {
      s = node_error(ctx, std::string(what) + " failed: " + e.what());
    } catch (...) {
      s = node_error(ctx, std::string(what) + " failed with an unknown exception");
    }
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options_.node_cpu)
      t.cpu_seconds = thread_cpu_seconds() - cpu_start + 1e-9 * double(rt.helper_cpu.ns.exchange(0));
    if (s && rt.error) s = *rt.error;
    if (!s && s.error().message().find("node '") != 0)
      s = node_error(ctx, s.error().message());
    return s;
  }

  void run_task(Task& t) {
    NodeRuntime& rt = nodes_[t.node];
    switch (t.kind) {
      case TaskKind::Process:
        rt.phase = NodeRuntime::Phase::Process;
        t.status = guarded(rt, t, [&](Context& ctx) { return rt.node->process(ctx); }, "process");
        break;
      case TaskKind::Source: {
        rt.phase = NodeRuntime::Phase::Source;
        rt.current_ts = rt.next_free.empty() ? kTimestampMin : rt.next_free[0];
        t.status = guarded(rt, t, [&](Context& ctx) { return rt.node->process(ctx); }, "process");
        break;
      }
      case TaskKind::Close:
        rt.phase = NodeRuntime::Phase::Close;
        for (auto& p : rt.current) p = Packet();
        t.status = guarded(rt, t, [&](Context& ctx) { return rt.node->close(ctx); }, "close");
        break;
    }
  }

  Status commit(Task& t) {
    NodeRuntime& rt = nodes_[t.node];
    report_.node_stats[t.node].calls++;
    report_.node_stats[t.node].seconds += t.seconds;
    report_.node_stats[t.node].cpu_seconds += t.cpu_seconds;
    if (!t.status) return t.status;
    bool emitted = false;
    for (size_t port = 0; port < rt.pending.size(); ++port) {
      const int s = rt.inst->output_streams[port];
      for (auto& packet : rt.pending[port]) {
        emitted = true;
        if (s < 0) continue;
        streams_[s].bound = packet.timestamp() + 1;
        report_.packets_per_stream[s]++;
        if (options_.observer) GROUNDED_RETURN_IF_ERROR(options_.observer(s, packet));
        for (const auto& c : graph_.streams[s].consumers)
          if (!c.filter || c.filter->matches(packet.shared_meta().get())) nodes_[c.node].queues[c.port].push_back(packet);
      }
      rt.pending[port].clear();
    }
    switch (t.kind) {
      case TaskKind::Process:
        for (size_t port = 0; port < rt.inst->output_streams.size(); ++port) {
          rt.next_free[port] = std::max(rt.next_free[port], t.ts + 1);
          const int s = rt.inst->output_streams[port];
          if (s >= 0) streams_[s].bound = std::max(streams_[s].bound, t.ts + 1);
        }
        for (auto& p : rt.current) p = Packet();
        break;
      case TaskKind::Source:
        if (emitted || rt.stopped) {
          rt.idle_source_steps = 0;
        } else if (++rt.idle_source_steps > kMaxIdleSourceSteps) {
          return Error("source node '" + rt.inst->spec.id + "' (" + rt.inst->spec.type + ") made no progress: " +
                       std::to_string(kMaxIdleSourceSteps) + " calls emitted nothing and did not stop");
        }
        break;
      case TaskKind::Close:
        rt.closed = true;
        for (int s : rt.inst->output_streams)
          if (s >= 0) streams_[s].closed = true;
        break;
    }
    return {};
  }

  Status stall_report() const {
    std::string text = "the graph stalled:";
    for (const auto& rt : nodes_) {
      if (rt.closed) continue;
      text += " node '" + rt.inst->spec.id + "' waits on";
      const auto& ins = rt.inst->type->contract.inputs();
      for (size_t p = 0; p < rt.inst->input_streams.size(); ++p) {
        const int s = rt.inst->input_streams[p];
        if (s < 0 || streams_[s].closed) continue;
        const auto& prod = graph_.nodes[graph_.streams[s].producer.node];
        text += " input '" + ins[rt.inst->slot_port[p]].name + "' (stream '" + graph_.streams[s].name + "' from '" + prod.spec.id +
                "', " + std::to_string(rt.queues[p].size()) + " queued, next at >= " +
                std::to_string(streams_[s].bound) + " ns);";
      }
    }
    return Error(text);
  }

  const ValidatedGraph& graph_;
  const RunOptions& options_;
  RunReport& report_;
  ThreadPool pool_;
  detail::RunShared shared_;
  std::vector<StreamState> streams_;
  std::vector<NodeRuntime> nodes_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_progress_{};  // long ago: the first status shows at once
};

}  // namespace

Status run_graph(const ValidatedGraph& graph, const RunOptions& options, RunReport& report) {
  Run run(graph, options, report);
  Status s = run.execute();
  if (!s) run.collect_results();
  return s;
}

}  // namespace grounded
