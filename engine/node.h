// The node interface. A node type is a class with a static `contract()` and
// open / process / close, registered with GROUNDED_REGISTER_NODE:
//
//   class Scale : public grounded::Node {
//    public:
//     static grounded::Contract contract() {
//       return grounded::Contract("example.Scale", "Multiplies a matrix by a factor")
//           .input("in", "Matrix", "values").output("out", "Matrix", "scaled values")
//           .param_float("factor", 1.0, "multiplier");
//     }
//     grounded::Status process(grounded::Context& ctx) override { ... }
//   };
//   GROUNDED_REGISTER_NODE(Scale);
//
// What a node may rely on:
// - open() runs once before any process(), close() once after the last,
//   whether or not inputs ever carried a packet; the scheduler never calls
//   one node from two threads at once.
// - process() runs once per input timestamp, in increasing timestamp order;
//   the packets of all inputs at that timestamp are presented together (an
//   input without a packet at that timestamp reads as absent). A source (no
//   inputs) has process() called repeatedly until it calls ctx.stop().
// - close() runs at end of stream (all inputs closed); a collecting node emits
//   its data set there.
// - Nodes must not read wall clocks, global RNGs or hidden threads: use
//   ctx.rng() and ctx.parallel_for() so results are bit-identical on any
//   thread count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/contract.h"
#include "engine/packet.h"
#include "engine/status.h"

namespace grounded {

class ProgressDisplay;  // engine/progress_display.h

namespace detail {
struct NodeRuntime;
}

class Context {
 public:
  explicit Context(detail::NodeRuntime* runtime) : rt_(runtime) {}

  const std::string& node_id() const;
  const std::string& node_type() const;

  // --- parameters (validated at load; defaults filled in) -----------------
  const nlohmann::json& param_json(std::string_view name) const;
  // Every declared param by name, as the node's params check saw them (Contract::check_params).
  const nlohmann::json& params() const;
  template <class T>
  T param(std::string_view name) const {
    return param_json(name).get<T>();
  }

  // --- inputs at the current timestamp ------------------------------------
  Timestamp timestamp() const;
  bool wired(std::string_view input) const;  // optional inputs may be unwired
  bool has(std::string_view input) const;    // a packet at this timestamp
  const Packet& packet(std::string_view input) const;
  template <class T>
  const T& input(std::string_view name) const {
    return packet(name).get<T>();
  }
  // A `many` input (Contract::input_many): its streams in wiring order, 0..input_count-1.
  size_t input_count(std::string_view input) const;
  bool has(std::string_view input, size_t index) const;
  const Packet& packet(std::string_view input, size_t index) const;
  template <class T>
  const T& input(std::string_view name, size_t index) const {
    return packet(name, index).get<T>();
  }
  // The name of the stream wired to input `index` (e.g. to key results by stream).
  const std::string& input_stream(std::string_view input, size_t index) const;

  // --- outputs ---------------------------------------------------------------
  // Timestamps on one stream must strictly increase. Without an explicit time
  // a packet is stamped with the current input timestamp in process(), and
  // with the next free timestamp of the stream in a source or in close().
  void emit_packet(std::string_view output, Packet packet);
  template <class T>
  void emit(std::string_view output, T value, std::shared_ptr<const Metadata> meta = nullptr) {
    emit_packet(output, Packet::make<T>(std::move(value), default_output_time(output), meta ? meta : current_meta()));
  }
  template <class T>
  void emit_at(std::string_view output, T value, Timestamp ts, std::shared_ptr<const Metadata> meta = nullptr) {
    emit_packet(output, Packet::make<T>(std::move(value), ts, std::move(meta)));
  }
  Timestamp default_output_time(std::string_view output) const;
  // The metadata of the first input packet at this timestamp, if any.
  std::shared_ptr<const Metadata> current_meta() const;
  bool output_wired(std::string_view output) const;

  // --- sources ---------------------------------------------------------------
  void stop();  // no more packets from this source
  bool stopped() const;

  // --- results.json and files -------------------------------------------------
  // The value stored under results[<node id>] (deterministic content only).
  nlohmann::json& result();
  // A path for a file this node writes; relative paths resolve under the
  // run's output directory, which exists.
  std::filesystem::path output_path(const std::string& path) const;
  // Absolute paths as given; relative ones against the graph file's folder.
  std::filesystem::path input_path(const std::string& path) const;
  // The graph's `hal:` section ({binding: sim, ...}; `grounded run --hal` sets its binding), for
  // the nodes that drive a robot. An empty object when the graph has none.
  const nlohmann::json& hal() const;

  // --- determinism helpers -------------------------------------------------
  // Seeded from (graph seed, node id), never from time.
  std::mt19937_64& rng();
  uint64_t seed() const;
  // Runs body(begin, end) over [0, n) in chunks of `grain`, on the run's
  // threads (the caller takes part). Chunk boundaries depend only on n and
  // grain, so a body that writes disjoint outputs per index is deterministic.
  void parallel_for(size_t n, size_t grain, const std::function<void(size_t, size_t)>& body) const;
  int threads() const;

  // Simulated seconds this node advanced a simulation by (a sim-bound source):
  // summed over nodes into results.json provenance `sim_s`, beside `wall_s`.
  void add_simulated_seconds(double seconds);
  // For the person running the graph, on stderr (engine/progress_display.h; never results):
  // a note is printed once as a line (something worth knowing: a feature never seen, trials
  // skipped); a status is the node's latest state ("trial 18/40, 34 s left"), shown on the
  // terminal's status line, or in a log as a line at most once a minute. An empty status
  // removes the node's. Both print nothing with --quiet, or where the run has no display. A
  // warning is a note that --quiet does not silence ("[node] warning: ..."): for what the person
  // must know to trust the run, as a real robot's control cycle running late.
  void note(const std::string& text) const;
  void warn(const std::string& text) const;
  void status(const std::string& text) const;
  // The run's display, for a node that must ask the person at the terminal something
  // (ProgressDisplay::begin_question); null where the run has none.
  ProgressDisplay* progress_display() const;

 private:
  friend Status node_error(const Context& ctx, const std::string& message);  // reads the call's phase
  detail::NodeRuntime* rt_;
};

class Node {
 public:
  virtual ~Node() = default;
  virtual Status open(Context&) { return {}; }
  virtual Status process(Context& ctx) = 0;
  virtual Status close(Context&) { return {}; }
};

// Turns an algorithm's std::exception into an engine Error naming the node.
Status node_error(const Context& ctx, const std::string& message);

}  // namespace grounded
