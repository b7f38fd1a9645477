#include "tests/engine/testing_nodes.h"

#include <filesystem>
#include <stdexcept>

#include "engine/bytes.h"
#include "engine/cpu_time.h"
#include "engine/registry.h"
#include "nodes/data/table.h"

GROUNDED_REGISTER_TYPE(int64_t, "Int64", [](grounded::PayloadType& t) {
  t.doc = "a 64-bit integer (tests)";
  t.to_json = [](const void* p) { return nlohmann::json(*static_cast<const int64_t*>(p)); };
  t.serialize = [](const void* p) {
    grounded::ByteWriter w;
    w.write_i64(*static_cast<const int64_t*>(p));
    return w.take();
  };
  t.deserialize = [](std::string_view bytes) -> grounded::Expected<std::shared_ptr<const void>> {
    grounded::ByteReader r(bytes);
    auto v = r.read_i64();
    if (!v) return v.error();
    GROUNDED_RETURN_IF_ERROR(r.expect_end());
    return std::shared_ptr<const void>(std::make_shared<const int64_t>(*v));
  };
});

namespace grounded::testing {

void link_testing_nodes() {}

namespace {

// Emits 0, 1, ..., count-1 at t = i * period_ns, each with trial = i.
class Counter : public Node {
 public:
  static Contract contract() {
    return Contract("test.Counter", "emits count integers")
        .output("out", "Int64", "0..count-1")
        .param_int("count", 5, "how many", 0, 1e9)
        .param_int("period_ns", 1000, "time between packets", 1, 1e12)
        .param_int("per_call", 1, "packets per process() call", 1, 1000);
  }
  Status process(Context& ctx) override {
    for (int k = 0; k < ctx.param<int>("per_call"); ++k) {
      if (next_ >= ctx.param<int64_t>("count")) {
        ctx.stop();
        return {};
      }
      auto meta = std::make_shared<Metadata>();
      meta->trial = next_;
      ctx.emit_at<int64_t>("out", next_, next_ * ctx.param<int64_t>("period_ns"), meta);
      ++next_;
    }
    return {};
  }

 private:
  int64_t next_ = 0;
};
GROUNDED_REGISTER_NODE(Counter);

class Scale : public Node {
 public:
  static Contract contract() {
    return Contract("test.Scale", "multiplies by a factor")
        .input("in", "Int64", "values")
        .output("out", "Int64", "scaled values")
        .param_int("factor", 1, "multiplier", -1000, 1000)
        .param_enum("mode", {"multiply", "negate"}, "multiply", "what to do");
  }
  Status process(Context& ctx) override {
    const int64_t v = ctx.input<int64_t>("in");
    ctx.emit<int64_t>("out", ctx.param<std::string>("mode") == "negate" ? -v : v * ctx.param<int64_t>("factor"));
    return {};
  }
};
GROUNDED_REGISTER_NODE(Scale);

// Sums whatever inputs carry a packet at this timestamp.
class Add : public Node {
 public:
  static Contract contract() {
    return Contract("test.Add", "adds two streams")
        .input("a", "Int64", "first")
        .optional_input("b", "Int64", "second")
        .output("sum", "Int64", "a + b (missing = 0)");
  }
  Status process(Context& ctx) override {
    int64_t s = 0;
    if (ctx.has("a")) s += ctx.input<int64_t>("a");
    if (ctx.wired("b") && ctx.has("b")) s += ctx.input<int64_t>("b");
    ctx.emit<int64_t>("sum", s);
    return {};
  }
};
GROUNDED_REGISTER_NODE(Add);

// Adds a seeded pseudo-random offset and does a parallel reduction, so that
// thread-count independence is actually exercised.
class Noise : public Node {
 public:
  static Contract contract() {
    return Contract("test.Noise", "adds seeded noise and a parallel checksum")
        .input("in", "Int64", "values")
        .output("out", "Int64", "values + noise")
        .param_int("work", 64, "parallel work items per packet", 1, 1e6);
  }
  Status process(Context& ctx) override {
    const size_t n = size_t(ctx.param<int64_t>("work"));
    std::vector<uint64_t> parts(n);
    const uint64_t base = ctx.rng()();
    ctx.parallel_for(n, 4, [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) parts[i] = (base ^ (i * 0x9e3779b97f4a7c15ull)) % 7;
    });
    uint64_t sum = 0;
    for (auto p : parts) sum += p;  // fixed order
    ctx.emit<int64_t>("out", ctx.input<int64_t>("in") + int64_t(base % 100) + int64_t(sum));
    return {};
  }
};
GROUNDED_REGISTER_NODE(Noise);

// Collects [timestamp, value] pairs into results.json; emits the total at close.
class Sink : public Node {
 public:
  static Contract contract() {
    return Contract("test.Sink", "collects values into results.json")
        .input("in", "Int64", "values")
        .output("total", "Int64", "sum of all values, at close");
  }
  Status process(Context& ctx) override {
    ctx.result().push_back({ctx.timestamp(), ctx.input<int64_t>("in")});
    total_ += ctx.input<int64_t>("in");
    return {};
  }
  Status close(Context& ctx) override {
    if (ctx.result().is_null()) ctx.result() = nlohmann::json::array();
    ctx.emit<int64_t>("total", total_);
    return {};
  }

 private:
  int64_t total_ = 0;
};
GROUNDED_REGISTER_NODE(Sink);

class Fail : public Node {
 public:
  static Contract contract() {
    return Contract("test.Fail", "fails on a chosen value")
        .input("in", "Int64", "values")
        .output("out", "Int64", "values before the failure")
        .param_int("at", std::nullopt, "the value to fail on");
  }
  Status process(Context& ctx) override {
    if (ctx.input<int64_t>("in") == ctx.param<int64_t>("at")) return node_error(ctx, "asked to fail");
    ctx.emit<int64_t>("out", ctx.input<int64_t>("in"));
    return {};
  }
};
GROUNDED_REGISTER_NODE(Fail);

// Emits on one output at a time that goes backwards: a contract violation.
class Backwards : public Node {
 public:
  static Contract contract() {
    return Contract("test.Backwards", "emits a decreasing timestamp").output("out", "Int64", "bad stream");
  }
  Status process(Context& ctx) override {
    ctx.emit_at<int64_t>("out", 1, 100);
    ctx.emit_at<int64_t>("out", 2, 50);
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(Backwards);

// A source that never emits and never stops: the engine must not hang on it.
class Idle : public Node {
 public:
  static Contract contract() { return Contract("test.Idle", "produces nothing, forever").output("out", "Int64", "nothing"); }
  Status process(Context&) override { return {}; }
};
GROUNDED_REGISTER_NODE(Idle);

// Sums each stream of a `many` input; results: {stream name: sum}.
class SumMany : public Node {
 public:
  static Contract contract() {
    return Contract("test.SumMany", "sums each of several streams")
        .input_many("in", "Int64", "values")
        .param_float("simulated_s", 0.0, "reported as simulated seconds per packet");
  }
  Status process(Context& ctx) override {
    for (size_t i = 0; i < ctx.input_count("in"); ++i) {
      if (!ctx.has("in", i)) continue;
      auto& r = ctx.result()[ctx.input_stream("in", i)];
      r = r.is_null() ? ctx.input<int64_t>("in", i) : r.get<int64_t>() + ctx.input<int64_t>("in", i);
      ctx.add_simulated_seconds(ctx.param<double>("simulated_s"));
    }
    return {};
  }
};
GROUNDED_REGISTER_NODE(SumMany);

class TruthSource : public Node {
 public:
  static Contract contract() {
    return Contract("test.TruthSource", "emits ground-truth labels").output("truth", "TruthLabels", "labels");
  }
  Status process(Context& ctx) override {
    ctx.emit_at("truth", data::TruthLabels{{"a", "b"}, {"container", "non-container"}}, 0);
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(TruthSource);

class TruthSink : public Node {
 public:
  static Contract contract() {
    return Contract("eval.TestTruthSink", "counts truth labels").input("truth", "TruthLabels", "labels");
  }
  Status process(Context& ctx) override {
    ctx.result() = ctx.input<data::TruthLabels>("truth").items.size();
    return {};
  }
};
GROUNDED_REGISTER_NODE(TruthSink);

class TruthReader : public Node {
 public:
  static Contract contract() {
    return Contract("test.TruthReader", "a learning node that must not see truth")
        .input("truth", "TruthLabels", "labels");
  }
  Status process(Context&) override { return {}; }
};
GROUNDED_REGISTER_NODE(TruthReader);

// A node with its own check of its params (Contract::check_params): `words` must be words it
// knows and `file` a file that exists beside the graph; the word "throw" makes the check throw.
class Vocabulary : public Node {
 public:
  static Contract contract() {
    return Contract("test.Vocabulary", "knows a few words")
        .output("out", "Int64", "nothing")
        .param_list("words", ParamKind::StringList, nlohmann::json::array(), "one, two or three")
        .param_string("file", "", "a file beside the graph; empty: none")
        .check_params([](const nlohmann::json& params, const ParamCheckEnv& env) {
          std::vector<ParamProblem> out;
          for (const auto& w : params.at("words")) {
            if (w == "throw") throw std::runtime_error("the check threw");
            if (w != "one" && w != "two" && w != "three")
              out.push_back({"words", "'" + w.get<std::string>() + "' is not a word this node knows"});
          }
          const auto file = params.at("file").get<std::string>();
          if (!file.empty() && !std::filesystem::exists(env.input_path(file)))
            out.push_back({"file", "no file " + env.input_path(file).string()});
          return out;
        });
  }
  Status process(Context& ctx) override {
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(Vocabulary);

// Burns CPU for the profile's tests: each packet spins `ms` of its thread's CPU time, on the
// task's thread and in `chunks` parallel_for chunks of `ms` each.
class Burn : public Node {
 public:
  static Contract contract() {
    return Contract("test.Burn", "spends known CPU time per packet")
        .input("in", "Int64", "values")
        .param_int("ms", 20, "CPU milliseconds per spin", 0, 1e4)
        .param_int("chunks", 0, "parallel_for chunks that spin as well", 0, 64);
  }
  Status process(Context& ctx) override {
    const double ms = double(ctx.param<int64_t>("ms"));
    spin(ms);
    ctx.parallel_for(size_t(ctx.param<int64_t>("chunks")), 1, [&](size_t, size_t) { spin(ms); });
    return {};
  }

 private:
  static void spin(double ms) {
    const double until = thread_cpu_seconds() + ms / 1000;
    volatile double x = 0;
    while (thread_cpu_seconds() < until) x = x + 1;
  }
};
GROUNDED_REGISTER_NODE(Burn);

// Tells the person running it a note and a warning at its first packet (the display's tests).
class Tell : public Node {
 public:
  static Contract contract() {
    return Contract("test.Tell", "a note and a warning at the first packet")
        .input("in", "Int64", "values")
        .param_string("note", "a note", "the note's text")
        .param_string("warning", "a warning", "the warning's text");
  }
  Status process(Context& ctx) override {
    if (told_) return {};
    told_ = true;
    ctx.note(ctx.param<std::string>("note"));
    ctx.warn(ctx.param<std::string>("warning"));
    return {};
  }

 private:
  bool told_ = false;
};
GROUNDED_REGISTER_NODE(Tell);

}  // namespace
}  // namespace grounded::testing
