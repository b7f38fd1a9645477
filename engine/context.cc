// Context: a node's view of the run (engine/node.h documents the contract).
#include <algorithm>
#include <cstdio>
#include <thread>

#include "engine/cpu_time.h"
#include "engine/runtime.h"

namespace grounded {

using detail::NodeRuntime;

namespace {
int port_index(const std::vector<PortSpec>& ports, std::string_view name) {
  for (size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return int(i);
  return -1;
}

[[noreturn]] void misuse(const NodeRuntime* rt, const std::string& what) {
  // A node asking for a port or param its own contract does not declare is a
  // bug in that node, found the first time it runs.
  std::fprintf(stderr, "grounded: node '%s' (%s): %s\n", rt->inst->spec.id.c_str(), rt->inst->spec.type.c_str(),
               what.c_str());
  std::abort();
}

int input_port(const NodeRuntime* rt, std::string_view name) {
  const int p = port_index(rt->inst->type->contract.inputs(), name);
  if (p < 0) misuse(rt, "reads undeclared input '" + std::string(name) + "'");
  return p;
}
int output_port(const NodeRuntime* rt, std::string_view name) {
  const int p = port_index(rt->inst->type->contract.outputs(), name);
  if (p < 0) misuse(rt, "writes undeclared output '" + std::string(name) + "'");
  return p;
}
}  // namespace

const std::string& Context::node_id() const { return rt_->inst->spec.id; }
const std::string& Context::node_type() const { return rt_->inst->spec.type; }

const nlohmann::json& Context::params() const { return rt_->inst->params; }

const nlohmann::json& Context::param_json(std::string_view name) const {
  const auto it = rt_->inst->params.find(std::string(name));
  if (it == rt_->inst->params.end()) misuse(rt_, "reads undeclared param '" + std::string(name) + "'");
  return *it;
}

Timestamp Context::timestamp() const { return rt_->current_ts; }

bool Context::wired(std::string_view input) const { return rt_->inst->input_streams[input_port(rt_, input)] >= 0; }

bool Context::has(std::string_view input) const { return !rt_->current[input_port(rt_, input)].empty(); }

const Packet& Context::packet(std::string_view input) const {
  const Packet& p = rt_->current[input_port(rt_, input)];
  if (p.empty()) misuse(rt_, "reads input '" + std::string(input) + "' which has no packet now (check has())");
  return p;
}

size_t Context::input_count(std::string_view input) const { return rt_->inst->port_slots[input_port(rt_, input)].size(); }

namespace {
int slot_of(const NodeRuntime* rt, std::string_view input, size_t index) {
  const auto& slots = rt->inst->port_slots[input_port(rt, input)];
  if (index >= slots.size())
    misuse(rt, "reads input '" + std::string(input) + "' #" + std::to_string(index) + " of " + std::to_string(slots.size()));
  return slots[index];
}
}  // namespace

bool Context::has(std::string_view input, size_t index) const { return !rt_->current[slot_of(rt_, input, index)].empty(); }

const Packet& Context::packet(std::string_view input, size_t index) const {
  const Packet& p = rt_->current[slot_of(rt_, input, index)];
  if (p.empty()) misuse(rt_, "reads input '" + std::string(input) + "' #" + std::to_string(index) + " which has no packet now");
  return p;
}

const std::string& Context::input_stream(std::string_view input, size_t index) const {
  return rt_->shared->graph->streams[rt_->inst->input_streams[slot_of(rt_, input, index)]].name;
}

bool Context::output_wired(std::string_view output) const {
  return rt_->inst->output_streams[output_port(rt_, output)] >= 0;
}

Timestamp Context::default_output_time(std::string_view output) const {
  if (rt_->phase == NodeRuntime::Phase::Process) return rt_->current_ts;
  // Sources and closing nodes stamp from 0 on unless told otherwise.
  return std::max<Timestamp>(rt_->next_free[output_port(rt_, output)], 0);
}

std::shared_ptr<const Metadata> Context::current_meta() const {
  for (const auto& p : rt_->current)
    if (!p.empty() && p.shared_meta()) return p.shared_meta();
  return nullptr;
}

void Context::emit_packet(std::string_view output, Packet packet) {
  const int port = output_port(rt_, output);
  const PortSpec& spec = rt_->inst->type->contract.outputs()[port];
  if (packet.type().name != spec.type) misuse(rt_, "emits " + packet.type().name + " on output '" + spec.name + "' declared " + spec.type);
  if (rt_->error) return;
  if (packet.timestamp() < rt_->next_free[port]) {
    rt_->error = Error("node '" + rt_->inst->spec.id + "' emitted on output '" + spec.name + "' at t=" +
                       std::to_string(packet.timestamp()) + " ns, but timestamps on a stream must increase (next allowed: " +
                       std::to_string(rt_->next_free[port]) + " ns)");
    return;
  }
  if (rt_->phase == NodeRuntime::Phase::Process && packet.timestamp() < rt_->current_ts) {
    rt_->error = Error("node '" + rt_->inst->spec.id + "' emitted at t=" + std::to_string(packet.timestamp()) +
                       " ns while processing t=" + std::to_string(rt_->current_ts) + " ns (outputs may not go back in time)");
    return;
  }
  rt_->next_free[port] = packet.timestamp() + 1;
  rt_->pending[port].push_back(std::move(packet));
}

void Context::stop() { rt_->stopped = true; }
bool Context::stopped() const { return rt_->stopped; }

nlohmann::json& Context::result() { return rt_->result; }

std::filesystem::path Context::output_path(const std::string& path) const {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : rt_->shared->output_dir / p;
}

std::filesystem::path Context::input_path(const std::string& path) const {
  return grounded::input_path(rt_->shared->graph_dir, path);
}

const nlohmann::json& Context::hal() const { return rt_->shared->graph->spec.hal; }

std::mt19937_64& Context::rng() { return rt_->rng; }
uint64_t Context::seed() const { return rt_->seed; }

void Context::parallel_for(size_t n, size_t grain, const std::function<void(size_t, size_t)>& body) const {
  if (grain == 0) grain = 1;
  const size_t chunks = (n + grain - 1) / grain;
  // The profile's CPU time: a chunk run on another thread is counted to this node's task (one
  // run on the calling thread is in that thread's own CPU time already).
  const std::thread::id caller = std::this_thread::get_id();
  rt_->shared->pool->run(chunks, [&](size_t c) {
    if (!rt_->shared->node_cpu || std::this_thread::get_id() == caller)
      return body(c * grain, std::min(n, (c + 1) * grain));
    const double start = thread_cpu_seconds();
    body(c * grain, std::min(n, (c + 1) * grain));
    rt_->helper_cpu.ns += static_cast<long long>(1e9 * (thread_cpu_seconds() - start));
  });
}

int Context::threads() const { return rt_->shared->pool->threads(); }

void Context::add_simulated_seconds(double seconds) {
  if (seconds > 0) rt_->simulated_s += seconds;
}

void Context::note(const std::string& text) const {
  if (rt_->shared->progress) rt_->shared->progress->note(rt_->inst->spec.id, text);
}

void Context::warn(const std::string& text) const {
  if (rt_->shared->progress) rt_->shared->progress->warn(rt_->inst->spec.id, text);
}

void Context::status(const std::string& text) const {
  if (rt_->shared->progress) rt_->shared->progress->status(rt_->inst->spec.id, text);
}

ProgressDisplay* Context::progress_display() const { return rt_->shared->progress; }

Status node_error(const Context& ctx, const std::string& message) {
  // While it opens (or closes having seen nothing) a node has no time to name; a source, which
  // has no inputs, never has one, whatever it has emitted.
  const bool source = ctx.rt_->phase == detail::NodeRuntime::Phase::Source;
  const std::string when = ctx.timestamp() != kTimestampMin ? " at t=" + std::to_string(ctx.timestamp()) + " ns"
                           : source                        ? ""
                                                           : " before its first packet";
  return Error("node '" + ctx.node_id() + "' (" + ctx.node_type() + ")" + when + ": " + message);
}

}  // namespace grounded
