#include "engine/graph_validate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <set>

#include "engine/suggest.h"

namespace grounded {
namespace {

using nlohmann::json;

std::string who(const NodeSpec& n) { return "node '" + n.id + "'"; }

std::string describe(const json& v) {
  if (v.is_string()) return "string \"" + v.get<std::string>() + "\"";
  if (v.is_number_integer()) return "integer " + v.dump();
  if (v.is_number()) return "number " + v.dump();
  return std::string(v.type_name()) + " " + v.dump();
}

// 3 rather than 3.0, 1e+09 rather than 1000000000.0.
std::string number_text(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) return std::to_string(int64_t(x));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string check_scalar(ParamKind kind, const ParamSpec& spec, const json& v) {
  auto range = [&](double x) -> std::string {
    if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max)) {
      std::string r = "out of range: " + number_text(x) + " is not in [";
      r += (spec.min ? number_text(*spec.min) : "-inf") + ", " + (spec.max ? number_text(*spec.max) : "inf") + "]";
      return r;
    }
    return {};
  };
  switch (kind) {
    case ParamKind::Int:
      if (!v.is_number_integer()) return "wrong type: expected an integer, got " + describe(v);
      return range(double(v.get<int64_t>()));
    case ParamKind::Float:
      if (!v.is_number()) return "wrong type: expected a number, got " + describe(v);
      if (!std::isfinite(v.get<double>())) return "must be finite, got " + v.dump();
      return range(v.get<double>());
    case ParamKind::Bool:
      if (!v.is_boolean()) return "wrong type: expected true or false, got " + describe(v);
      return {};
    case ParamKind::String:
      if (!v.is_string()) return "wrong type: expected a string, got " + describe(v);
      return {};
    case ParamKind::Enum: {
      std::string list;
      for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      if (!v.is_string()) return "wrong type: expected one of " + list + ", got " + describe(v);
      const auto s = v.get<std::string>();
      if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
        return "'" + s + "' is not one of: " + list + did_you_mean(s, spec.choices);
      return {};
    }
    default: return {};
  }
}

}  // namespace

std::string check_param_value(const ParamSpec& spec, const json& v) {
  switch (spec.kind) {
    case ParamKind::IntList:
    case ParamKind::FloatList:
    case ParamKind::StringList: {
      if (!v.is_array()) return "wrong type: expected a list, got " + describe(v);
      const ParamKind elem = spec.kind == ParamKind::IntList     ? ParamKind::Int
                             : spec.kind == ParamKind::FloatList ? ParamKind::Float
                                                                 : ParamKind::String;
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string r = check_scalar(elem, spec, v[i]);
        if (!r.empty()) return "element " + std::to_string(i) + ": " + r;
      }
      return {};
    }
    case ParamKind::Any: return {};
    default: return check_scalar(spec.kind, spec, v);
  }
}

int ValidatedGraph::find_node(const std::string& id) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].spec.id == id) return int(i);
  return -1;
}

int ValidatedGraph::find_stream(const std::string& name) const {
  for (size_t i = 0; i < streams.size(); ++i)
    if (streams[i].name == name) return int(i);
  return -1;
}

namespace {

class Validator {
 public:
  Validator(GraphSpec spec, Diagnostics& d) : diag_(d) {
    graph_.spec = std::move(spec);
    for (const auto& n : graph_.spec.nodes) {
      NodeInstance inst;
      inst.spec = n;
      graph_.nodes.push_back(std::move(inst));
    }
  }

  ValidatedGraph run() {
    resolve_node_types();
    check_unique_ids();
    check_params();
    resolve_streams();
    run_params_checks();
    check_inputs_fed();
    check_types();
    check_ground_truth();
    sort_topologically();
    return std::move(graph_);
  }

 private:
  void resolve_node_types() {
    const auto names = NodeRegistry::instance().names();
    for (auto& n : graph_.nodes) {
      if (n.spec.type.empty()) continue;  // reported by the loader
      n.type = NodeRegistry::instance().find(n.spec.type);
      if (!n.type)
        diag_.add(who(n.spec) + ": unknown node type '" + n.spec.type + "'" + did_you_mean(n.spec.type, names),
                  n.spec.type_where);
    }
  }

  void check_unique_ids() {
    std::map<std::string, const NodeSpec*> seen;
    for (const auto& n : graph_.nodes) {
      if (n.spec.id.empty()) continue;
      auto [it, fresh] = seen.emplace(n.spec.id, &n.spec);
      if (!fresh)
        diag_.add("duplicate node id '" + n.spec.id + "' (first defined at " + it->second->id_where.to_string() + ")",
                  n.spec.id_where);
    }
  }

  void check_params() {
    for (auto& n : graph_.nodes) {
      if (!n.type) continue;
      const Contract& c = n.type->contract;
      std::vector<std::string> declared;
      for (const auto& p : c.params()) declared.push_back(p.name);
      for (const auto& e : n.spec.params) {
        if (e.broken) continue;
        const ParamSpec* p = c.find_param(e.name);
        if (!p) {
          diag_.add(who(n.spec) + ": unknown param '" + e.name + "' for " + c.type() + did_you_mean(e.name, declared),
                    e.where);
          continue;
        }
        const std::string reason = check_param_value(*p, e.value);
        if (!reason.empty()) {
          diag_.add(who(n.spec) + ": param '" + e.name + "': " + reason, e.where);
          continue;
        }
        // An integer written where a float is declared is a float.
        n.params[e.name] = (p->kind == ParamKind::Float) ? json(e.value.get<double>()) : e.value;
      }
      for (const auto& p : c.params()) {
        if (n.params.contains(p.name)) continue;
        const bool given = std::any_of(n.spec.params.begin(), n.spec.params.end(),
                                       [&](const ParamEntry& e) { return e.name == p.name; });
        if (given) continue;  // given but invalid: already reported
        if (p.required())
          diag_.add(who(n.spec) + ": missing required param '" + p.name + "' (" + param_kind_name(p.kind) + ": " +
                        p.doc + ")",
                    n.spec.where);
        else
          n.params[p.name] = *p.default_value;
      }
    }
  }

  // The nodes' own checks (Contract::check_params), on nodes whose params all passed the
  // declared ones: a check reads every param, and a missing or mistyped one is reported already.
  // After resolve_streams, so a check can ask which inputs are wired (ParamCheckEnv::wired).
  void run_params_checks() {
    for (auto& n : graph_.nodes) {
      if (!n.type || n.type->contract.params_checks().empty() || !params_passed(n)) continue;
      ParamCheckEnv env{graph_.spec.dir(), {}};
      const auto& inputs = n.type->contract.inputs();
      for (size_t p = 0; p < inputs.size() && p < n.port_slots.size(); ++p)
        if (!n.port_slots[p].empty()) env.wired_inputs.push_back(inputs[p].name);
      for (const auto& check : n.type->contract.params_checks()) {
        std::vector<ParamProblem> problems;
        try {
          problems = check(n.params, env);
        } catch (const std::exception& e) {
          diag_.add(who(n.spec) + ": " + e.what(), n.spec.where);
          continue;
        }
        for (const auto& p : problems) {
          SourceLocation where = n.spec.where;
          for (const auto& e : n.spec.params)
            if (e.name == p.param) where = e.where;
          diag_.add(who(n.spec) + ": param '" + p.param + "': " + p.reason, where);
        }
      }
    }
  }

  static bool params_passed(const NodeInstance& n) {
    for (const auto& p : n.type->contract.params())
      if (!n.params.contains(p.name)) return false;
    for (const auto& e : n.spec.params)
      if (e.broken || !n.params.contains(e.name)) return false;
    return true;
  }

  void resolve_streams() {
    std::map<std::string, int> index;
    auto stream = [&](const std::string& name) {
      auto [it, fresh] = index.emplace(name, int(graph_.streams.size()));
      if (fresh) graph_.streams.push_back({name, nullptr, {}, {}});
      return it->second;
    };
    for (size_t ni = 0; ni < graph_.nodes.size(); ++ni) {
      auto& n = graph_.nodes[ni];
      if (!n.type) continue;
      const Contract& c = n.type->contract;
      n.output_streams.assign(c.outputs().size(), -1);
      n.input_streams.assign(c.inputs().size(), -1);
      n.slot_port.resize(c.inputs().size());
      for (size_t p = 0; p < c.inputs().size(); ++p) n.slot_port[p] = int(p);
      n.port_slots.assign(c.inputs().size(), {});
      std::vector<std::string> outs, ins;
      for (const auto& p : c.outputs()) outs.push_back(p.name);
      for (const auto& p : c.inputs()) ins.push_back(p.name);
      for (const auto& w : n.spec.outputs) {
        const auto it = std::find(outs.begin(), outs.end(), w.port);
        if (it == outs.end()) {
          diag_.add(who(n.spec) + ": unknown output port '" + w.port + "' of " + c.type() + did_you_mean(w.port, outs),
                    w.where);
          continue;
        }
        const int port = int(it - outs.begin());
        const int s = stream(w.stream);
        StreamInfo& info = graph_.streams[s];
        if (info.producer.node >= 0) {
          const auto& other = graph_.nodes[info.producer.node];
          diag_.add("stream '" + w.stream + "' has two producers: " + who(n.spec) + " output '" + w.port +
                        "' and node '" + other.spec.id + "' output '" +
                        other.type->contract.outputs()[info.producer.port].name + "'",
                    w.where);
          continue;
        }
        info.producer = {int(ni), port, nullptr};
        n.output_streams[port] = s;
      }
      for (const auto& w : expand_patterns(n)) {
        const auto it = std::find(ins.begin(), ins.end(), w.port);
        if (it == ins.end()) {
          diag_.add(who(n.spec) + ": unknown input port '" + w.port + "' of " + c.type() + did_you_mean(w.port, ins),
                    w.where);
          continue;
        }
        const int port = int(it - ins.begin());
        if (!n.port_slots[port].empty() && !c.inputs()[port].many) {
          diag_.add(who(n.spec) + ": input '" + w.port + "' of " + c.type() + " takes one stream, not a list", w.where);
          continue;
        }
        int slot = port;
        if (!n.port_slots[port].empty()) {
          slot = int(n.input_streams.size());
          n.input_streams.push_back(-1);
          n.slot_port.push_back(port);
        }
        const int s = stream(w.stream);
        graph_.streams[s].consumers.push_back({int(ni), slot, w.filter});
        n.input_streams[slot] = s;
        n.port_slots[port].push_back(slot);
      }
    }
  }

  // The graph's produced stream names, for `*` patterns in the inputs of `many` ports.
  std::vector<std::string> produced_names() const {
    std::set<std::string> names;
    for (const auto& n : graph_.nodes)
      for (const auto& w : n.spec.outputs) names.insert(w.stream);
    return {names.begin(), names.end()};
  }

  static bool glob_match(const std::string& pattern, const std::string& text) {
    // `*` matches any run of characters (iterative, with backtracking to the last star).
    size_t p = 0, t = 0, star = std::string::npos, mark = 0;
    while (t < text.size()) {
      if (p < pattern.size() && pattern[p] == '*') star = p++, mark = t;
      else if (p < pattern.size() && pattern[p] == text[t]) ++p, ++t;
      else if (star != std::string::npos) p = star + 1, t = ++mark;
      else return false;
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
  }

  // A node's input wires with every `*` pattern replaced by the streams it matches, in name order.
  std::vector<Wire> expand_patterns(const NodeInstance& n) {
    std::vector<Wire> out;
    for (const auto& w : n.spec.inputs) {
      if (w.stream.find('*') == std::string::npos) {
        out.push_back(w);
        continue;
      }
      const PortSpec* port = n.type->contract.find_input(w.port);
      if (port && !port->many) {
        diag_.add(who(n.spec) + ": input '" + w.port + "' takes one stream; the pattern '" + w.stream +
                      "' is for inputs that take a list",
                  w.where);
        continue;
      }
      if (produced_.empty()) produced_ = produced_names();
      size_t matched = 0;
      for (const auto& name : produced_)
        if (glob_match(w.stream, name)) {
          Wire e = w;
          e.stream = name;
          out.push_back(std::move(e));
          ++matched;
        }
      if (matched == 0) diag_.add(who(n.spec) + ": input '" + w.port + "': the pattern '" + w.stream + "' matches no stream", w.where);
    }
    return out;
  }

  void check_inputs_fed() {
    std::vector<std::string> produced;
    for (const auto& s : graph_.streams)
      if (s.producer.node >= 0) produced.push_back(s.name);
    for (const auto& n : graph_.nodes) {
      if (!n.type) continue;
      const auto& ins = n.type->contract.inputs();
      for (size_t slot = 0; slot < n.input_streams.size(); ++slot) {
        const PortSpec& port = ins[n.slot_port[slot]];
        const int s = n.input_streams[slot];
        if (s < 0) {
          if (!port.optional)
            diag_.add(who(n.spec) + ": input '" + port.name + "' (" + port.type + ") is fed by no stream",
                      n.spec.where);
          continue;
        }
        if (graph_.streams[s].producer.node < 0) {
          const Wire& w = wire_of(n.spec.inputs, port.name);
          diag_.add(who(n.spec) + ": input '" + port.name + "' reads stream '" + graph_.streams[s].name +
                        "', which no node produces" + did_you_mean(graph_.streams[s].name, produced),
                    w.where);
        }
      }
    }
  }

  static const Wire& wire_of(const std::vector<Wire>& wires, const std::string& port) {
    for (const auto& w : wires)
      if (w.port == port) return w;
    static const Wire kNone;
    return kNone;
  }

  void check_types() {
    for (auto& s : graph_.streams) {
      if (s.producer.node < 0) continue;
      const auto& prod = graph_.nodes[s.producer.node];
      const PortSpec& out = prod.type->contract.outputs()[s.producer.port];
      s.type = PayloadTypeRegistry::instance().find(out.type);
      if (!s.type)
        diag_.add("node type " + prod.type->contract.type() + " declares output '" + out.name +
                      "' of unregistered payload type '" + out.type + "'",
                  wire_of(prod.spec.outputs, out.name).where);
      for (const auto& c : s.consumers) {
        const auto& cons = graph_.nodes[c.node];
        const PortSpec& in = cons.type->contract.inputs()[cons.slot_port[c.port]];
        if (in.type != out.type && in.type != "Any")
          diag_.add(who(cons.spec) + ": input '" + in.name + "' expects " + in.type + " but stream '" + s.name +
                        "' carries " + out.type + " (from node '" + prod.spec.id + "' output '" + out.name + "')",
                    wire_of(cons.spec.inputs, in.name).where);
      }
    }
  }

  void check_ground_truth() {
    for (const auto& s : graph_.streams) {
      if (!s.type || !s.type->ground_truth) continue;
      for (const auto& c : s.consumers) {
        const auto& cons = graph_.nodes[c.node];
        if (cons.type->contract.is_evaluation()) continue;
        diag_.add(who(cons.spec) + " (" + cons.type->contract.type() + ") reads ground-truth stream '" + s.name +
                      "' (" + s.type->name + "); only evaluation nodes (eval.*) may see ground truth",
                  wire_of(cons.spec.inputs, cons.type->contract.inputs()[cons.slot_port[c.port]].name).where);
      }
    }
  }

  // Kahn's algorithm; among ready nodes the earliest in the file goes first.
  void sort_topologically() {
    const size_t n = graph_.nodes.size();
    std::vector<std::set<int>> downstream(n);
    std::vector<int> indegree(n, 0);
    for (const auto& s : graph_.streams) {
      if (s.producer.node < 0) continue;
      for (const auto& c : s.consumers)
        if (downstream[s.producer.node].insert(c.node).second) ++indegree[c.node];
    }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    for (size_t i = 0; i < n; ++i)
      if (indegree[i] == 0) ready.push(int(i));
    std::vector<int> order;
    while (!ready.empty()) {
      const int i = ready.top();
      ready.pop();
      order.push_back(i);
      for (int d : downstream[i])
        if (--indegree[d] == 0) ready.push(d);
    }
    if (order.size() != n) {
      report_cycle(downstream, indegree);
      return;
    }
    std::vector<int> new_index(n);
    for (size_t k = 0; k < n; ++k) new_index[order[k]] = int(k);
    std::vector<NodeInstance> sorted;
    for (int i : order) sorted.push_back(std::move(graph_.nodes[i]));
    graph_.nodes = std::move(sorted);
    for (auto& s : graph_.streams) {
      if (s.producer.node >= 0) s.producer.node = new_index[s.producer.node];
      for (auto& c : s.consumers) c.node = new_index[c.node];
    }
  }

  void report_cycle(const std::vector<std::set<int>>& downstream, const std::vector<int>& indegree) {
    // Walk from a node left over by Kahn's algorithm until a node repeats.
    int start = -1;
    for (size_t i = 0; i < indegree.size(); ++i)
      if (indegree[i] > 0) {
        start = int(i);
        break;
      }
    std::vector<int> path;
    std::vector<int> pos(indegree.size(), -1);
    int cur = start;
    while (pos[cur] < 0) {
      pos[cur] = int(path.size());
      path.push_back(cur);
      int next = -1;
      for (int d : downstream[cur])
        if (indegree[d] > 0) {
          next = d;
          break;
        }
      if (next < 0) break;
      cur = next;
    }
    std::string text;
    for (size_t k = size_t(std::max(pos[cur], 0)); k < path.size(); ++k) text += "'" + graph_.nodes[path[k]].spec.id + "' -> ";
    text += "'" + graph_.nodes[cur].spec.id + "'";
    diag_.add("the graph has a cycle: " + text, graph_.nodes[cur].spec.where);
  }

  Diagnostics& diag_;
  ValidatedGraph graph_;
  std::vector<std::string> produced_;  // lazily, for `*` patterns
};

}  // namespace

ValidatedGraph validate_graph(GraphSpec spec, Diagnostics& diagnostics) {
  return Validator(std::move(spec), diagnostics).run();
}

}  // namespace grounded
