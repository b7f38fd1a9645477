// Engine overhead: packets per second and nanoseconds per hop through a
// chain of 10 pass-through nodes, against the same chain as direct function
// calls, with 8-byte and 1 MiB payloads. Payloads are shared, never copied,
// so the cost per hop should not depend on the payload size.
//   build/bench/engine/engine_overhead
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "engine/graph_loader.h"
#include "engine/graph_validate.h"
#include "engine/registry.h"
#include "engine/scheduler.h"

namespace {

using namespace grounded;

using Blob = std::vector<char>;

}  // namespace

GROUNDED_REGISTER_TYPE(Blob, "BenchBlob");

namespace {

class Source : public Node {
 public:
  static Contract contract() {
    return Contract("bench.Source", "emits `count` shared blobs of `bytes` bytes")
        .output("out", "BenchBlob", "blobs")
        .param_int("count", 1000, "packets", 0, 1e9)
        .param_int("bytes", 8, "payload size", 1, 1 << 30);
  }
  Status open(Context& ctx) override {
    blob_ = std::make_shared<const Blob>(size_t(ctx.param<int64_t>("bytes")), 'x');
    return {};
  }
  Status process(Context& ctx) override {
    if (next_ == ctx.param<int64_t>("count")) {
      ctx.stop();
      return {};
    }
    ctx.emit_packet("out", Packet(blob_, &payload_type<Blob>(), next_++, nullptr));
    return {};
  }

 private:
  std::shared_ptr<const Blob> blob_;
  int64_t next_ = 0;
};
GROUNDED_REGISTER_NODE(Source);

class Pass : public Node {
 public:
  static Contract contract() {
    return Contract("bench.Pass", "forwards its input").input("in", "BenchBlob", "in").output("out", "BenchBlob", "out");
  }
  Status process(Context& ctx) override {
    ctx.emit_packet("out", ctx.packet("in"));
    return {};
  }
};
GROUNDED_REGISTER_NODE(Pass);

class Sink : public Node {
 public:
  static Contract contract() { return Contract("bench.Sink", "counts packets").input("in", "BenchBlob", "in"); }
  Status process(Context& ctx) override {
    benchmark::DoNotOptimize(ctx.packet("in").raw());
    return {};
  }
};
GROUNDED_REGISTER_NODE(Sink);

constexpr int kHops = 10;
constexpr int64_t kPackets = 2000;

ValidatedGraph chain(int64_t bytes) {
  std::string yaml = "graph: chain\nnodes:\n  - {id: src, type: bench.Source, params: {count: " +
                     std::to_string(kPackets) + ", bytes: " + std::to_string(bytes) + "}, outputs: {out: s0}}\n";
  for (int i = 0; i < kHops; ++i)
    yaml += "  - {id: p" + std::to_string(i) + ", type: bench.Pass, inputs: {in: s" + std::to_string(i) +
            "}, outputs: {out: s" + std::to_string(i + 1) + "}}\n";
  yaml += "  - {id: sink, type: bench.Sink, inputs: {in: s" + std::to_string(kHops) + "}}\n";
  Diagnostics d;
  auto g = validate_graph(load_graph_text(yaml, "chain.yaml", {}, d), d);
  if (!d.ok()) std::abort();
  return g;
}

void BM_GraphChain(benchmark::State& state) {
  const ValidatedGraph g = chain(state.range(0));
  RunOptions options;
  options.threads = int(state.range(1));
  for (auto _ : state) {
    RunReport report;
    if (!run_graph(g, options, report)) state.SkipWithError("run failed");
  }
  state.SetItemsProcessed(state.iterations() * kPackets);
  state.counters["ns_per_hop"] = benchmark::Counter(double(state.iterations() * kPackets * (kHops + 1)),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GraphChain)->ArgsProduct({{8, 1 << 20}, {1, 2}})->ArgNames({"bytes", "threads"})->Unit(benchmark::kMillisecond);

// The same work as direct calls: a shared payload handed down 10 functions.
__attribute__((noinline)) const void* pass(const std::shared_ptr<const Blob>& p) { return p.get(); }

void BM_DirectChain(benchmark::State& state) {
  auto blob = std::make_shared<const Blob>(size_t(state.range(0)), 'x');
  for (auto _ : state) {
    for (int64_t i = 0; i < kPackets; ++i) {
      std::shared_ptr<const Blob> p = blob;
      for (int h = 0; h <= kHops; ++h) {
        std::shared_ptr<const Blob> next = p;  // one reference-count hop, as a packet copy
        benchmark::DoNotOptimize(pass(next));
        p = std::move(next);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kPackets);
  state.counters["ns_per_hop"] = benchmark::Counter(double(state.iterations() * kPackets * (kHops + 1)),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DirectChain)->Arg(8)->Arg(1 << 20)->ArgName("bytes")->Unit(benchmark::kMillisecond);

}  // namespace
