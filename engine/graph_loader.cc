#include "engine/graph_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "engine/suggest.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string> kTopKeys = {"graph", "description", "params", "hal", "nodes"};
const std::vector<std::string> kNodeKeys = {"id", "type", "params", "inputs", "outputs", "doc"};
const std::vector<std::string> kIncludeKeys = {"include", "with"};
const std::vector<std::string> kForeachKeys = {"foreach", "nodes", "include", "with"};
constexpr int kMaxIncludeDepth = 16;

std::string read_text(const fs::path& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = bool(in);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Variables visible while expanding: graph params, then include `with:` and
// foreach loop values (inner scopes shadow outer ones).
using Scope = std::map<std::string, json>;

class Expander {
 public:
  Expander(Diagnostics& diagnostics, GraphSpec& spec) : diag_(diagnostics), spec_(spec) {}

  SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.is_null()) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }

  // Scalar text -> JSON with YAML 1.2 core-schema typing; quoted stays string.
  static json scalar_to_json(const YAML::Node& node) {
    const std::string& s = node.Scalar();
    if (node.Tag() == "!") return s;  // quoted
    if (s.empty() || s == "~" || s == "null") return nullptr;
    if (s == "true" || s == "True") return true;
    if (s == "false" || s == "False") return false;
    static const std::regex int_re(R"([-+]?[0-9]+)");
    static const std::regex float_re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
    if (std::regex_match(s, int_re)) {
      try {
        return std::stoll(s);
      } catch (...) {
      }
    }
    if (std::regex_match(s, float_re)) return std::stod(s);
    if (s == ".inf" || s == "+.inf") return std::numeric_limits<double>::infinity();
    if (s == "-.inf") return -std::numeric_limits<double>::infinity();
    return s;
  }

  // ${name} substitution inside a scalar. A scalar that is exactly "${name}"
  // takes the variable's value with its type (a list stays a list).
  json substitute(const json& value, const Scope& scope, const SourceLocation& where) {
    if (!value.is_string()) return value;
    const std::string& s = value.get_ref<const std::string&>();
    if (s.find("${") == std::string::npos) return value;
    static const std::regex var_re(R"(\$\{([A-Za-z_][A-Za-z0-9_]*)\})");
    std::smatch whole;
    if (std::regex_match(s, whole, var_re)) return lookup(whole[1].str(), scope, where).value_or(json());
    std::string out;
    auto begin = s.cbegin();
    for (std::sregex_iterator it(s.begin(), s.end(), var_re), end; it != end; ++it) {
      out.append(begin, s.cbegin() + it->position());
      const auto v = lookup((*it)[1].str(), scope, where);
      if (v) out += v->is_string() ? v->get<std::string>() : v->dump();
      begin = s.cbegin() + it->position() + it->length();
    }
    out.append(begin, s.cend());
    return out;
  }

  std::optional<json> lookup(const std::string& name, const Scope& scope, const SourceLocation& where) {
    auto it = scope.find(name);
    if (it != scope.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& [k, v] : scope) names.push_back(k);
    diag_.add("undefined variable '${" + name + "}'" + did_you_mean(name, names), where);
    ++substitution_failures_;
    return std::nullopt;
  }

  // Any YAML value -> JSON, substituting variables in every scalar.
  json to_json(const YAML::Node& node, const Scope& scope) {
    switch (node.Type()) {
      case YAML::NodeType::Scalar: return substitute(scalar_to_json(node), scope, at(node));
      case YAML::NodeType::Sequence: {
        json out = json::array();
        for (const auto& item : node) out.push_back(to_json(item, scope));
        return out;
      }
      case YAML::NodeType::Map: {
        json out = json::object();
        for (const auto& kv : node) out[kv.first.Scalar()] = to_json(kv.second, scope);
        return out;
      }
      default: return nullptr;
    }
  }

  std::string to_string(const YAML::Node& node, const Scope& scope, const std::string& field) {
    const json v = to_json(node, scope);
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
    diag_.add("'" + field + "' must be a string", at(node));
    return {};
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        diag_.add("unknown " + what + " key '" + key + "'" + did_you_mean(key, allowed), at(kv.first));
    }
  }

  void expand_nodes(const YAML::Node& list, const Scope& scope, int depth) {
    if (!list.IsSequence()) {
      diag_.add("'nodes' must be a list of nodes", at(list));
      return;
    }
    for (const auto& item : list) {
      if (!item.IsMap()) {
        diag_.add("each entry of 'nodes' must be a mapping (a node, an include or a foreach)", at(item));
        continue;
      }
      if (item["foreach"]) {
        expand_foreach(item, scope, depth);
      } else if (item["include"]) {
        check_keys(item, kIncludeKeys, "include");
        expand_include(item, scope, depth);
      } else {
        expand_node(item, scope);
      }
    }
  }

  void expand_node(const YAML::Node& item, const Scope& scope) {
    check_keys(item, kNodeKeys, "node");
    NodeSpec node;
    node.where = at(item);
    if (const auto id = item["id"]) {
      node.id = to_string(id, scope, "id");
      node.id_where = at(id);
    } else {
      diag_.add("node has no 'id'", node.where);
    }
    const std::string who = node.id.empty() ? std::string("node") : "node '" + node.id + "'";
    if (const auto type = item["type"]) {
      node.type = to_string(type, scope, "type");
      node.type_where = at(type);
    } else {
      diag_.add(who + " has no 'type'", node.where);
    }
    if (const auto params = item["params"]) {
      if (!params.IsMap()) {
        diag_.add(who + ": 'params' must be a mapping", at(params));
      } else {
        for (const auto& kv : params) {
          const int failures = substitution_failures_;
          json value = to_json(kv.second, scope);
          node.params.push_back({kv.first.Scalar(), std::move(value), at(kv.second), failures != substitution_failures_});
        }
      }
    }
    read_input_wires(item["inputs"], who, scope, node.inputs);
    read_wires(item["outputs"], "outputs", who, scope, node.outputs);
    spec_.nodes.push_back(std::move(node));
  }

  void read_wires(const YAML::Node& map, const std::string& field, const std::string& who, const Scope& scope,
                  std::vector<Wire>& out) {
    if (!map) return;
    if (!map.IsMap()) {
      diag_.add(who + ": '" + field + "' must be a mapping of port: stream", at(map));
      return;
    }
    for (const auto& kv : map) {
      if (!kv.second.IsScalar()) {
        diag_.add(who + ": " + field + "." + kv.first.Scalar() + " must name one stream", at(kv.second));
        continue;
      }
      out.push_back({kv.first.Scalar(), to_string(kv.second, scope, field + "." + kv.first.Scalar()), at(kv.first), nullptr});
    }
  }

  // inputs: port: STREAM | [STREAM, ...] | {stream: STREAM or list, where: {field: value or list}}
  // A list (or a variable holding one) wires a `many` port to several streams.
  void read_input_wires(const YAML::Node& map, const std::string& who, const Scope& scope, std::vector<Wire>& out) {
    if (!map) return;
    if (!map.IsMap()) {
      diag_.add(who + ": 'inputs' must be a mapping of port: stream", at(map));
      return;
    }
    for (const auto& kv : map) {
      const std::string port = kv.first.Scalar(), field = "inputs." + port;
      YAML::Node streams = kv.second;
      std::shared_ptr<const WireFilter> filter;
      if (kv.second.IsMap()) {
        check_keys(kv.second, {"stream", "where"}, "input wire");
        streams.reset(kv.second["stream"]);  // assignment would write into kv.second
        if (!streams) {
          diag_.add(who + ": " + field + " needs 'stream'", at(kv.second));
          continue;
        }
        if (const auto where = kv.second["where"]) filter = read_filter(where, who, field, scope);
      }
      const json v = to_json(streams, scope);
      std::vector<std::string> names;
      if (v.is_string()) names.push_back(v.get<std::string>());
      for (const auto& e : v.is_array() ? v : json::array()) {
        if (e.is_string()) names.push_back(e.get<std::string>());
        else diag_.add(who + ": " + field + ": every entry must name a stream", at(streams));
      }
      if (names.empty() && !v.is_array()) diag_.add(who + ": " + field + " must name a stream or a list of streams", at(streams));
      if (v.is_array() && v.empty()) diag_.add(who + ": " + field + " is an empty list", at(streams));
      for (auto& n : names) out.push_back({port, std::move(n), at(kv.first), filter});
    }
  }

  std::shared_ptr<const WireFilter> read_filter(const YAML::Node& where, const std::string& who,
                                                const std::string& field, const Scope& scope) {
    static const std::vector<std::string> kFields = {"object", "trial", "behaviour", "block", "modality"};
    if (!where.IsMap()) {
      diag_.add(who + ": " + field + ".where must be a mapping of metadata field: value", at(where));
      return nullptr;
    }
    check_keys(where, kFields, "metadata field (in " + field + ".where)");
    auto f = std::make_shared<WireFilter>();
    for (const auto& kv : where) {
      const json v = to_json(kv.second, scope);
      std::vector<std::string> values;
      for (const auto& e : v.is_array() ? v : json::array({v})) {
        if (e.is_string()) values.push_back(e.get<std::string>());
        else if (e.is_number_integer()) values.push_back(std::to_string(e.get<int64_t>()));
        else diag_.add(who + ": " + field + ".where." + kv.first.Scalar() + ": values must be strings or integers", at(kv.second));
      }
      f->fields.emplace_back(kv.first.Scalar(), std::move(values));
    }
    return f;
  }

  Scope with_scope(const YAML::Node& item, const Scope& scope) {
    Scope inner = scope;
    if (const auto with = item["with"]) {
      if (!with.IsMap()) {
        diag_.add("'with' must be a mapping of variable: value", at(with));
      } else {
        for (const auto& kv : with) inner[kv.first.Scalar()] = to_json(kv.second, scope);
      }
    }
    return inner;
  }

  void expand_include(const YAML::Node& item, const Scope& scope, int depth) {
    const auto inc = item["include"];
    const SourceLocation where = at(inc);
    if (depth >= kMaxIncludeDepth) {
      diag_.add("includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " (an include cycle?)", where);
      return;
    }
    const std::string rel = to_string(inc, scope, "include");
    if (rel.empty()) return;
    const fs::path path = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(dir_) / rel;
    bool ok = false;
    const std::string text = read_text(path, ok);
    if (!ok) {
      diag_.add("include of missing file '" + rel + "' (looked for " + path.string() + ")", where);
      return;
    }
    YAML::Node root;
    const std::string saved_file = file_, saved_dir = dir_;
    file_ = path.string();
    dir_ = path.parent_path().string();
    Scope inner = with_scope(item, scope);
    if (parse(text, root)) {
      if (!root.IsMap() || !root["nodes"]) {
        diag_.add("an included file must be a mapping with a 'nodes' list", at(root));
      } else {
        check_keys(root, {"graph", "description", "params", "nodes"}, "sub-graph");
        // A sub-graph's params are defaults for variables its includer did not set.
        if (const auto params = root["params"]; params && params.IsMap())
          for (const auto& kv : params)
            inner.try_emplace(kv.first.Scalar(), to_json(kv.second, inner));
        expand_nodes(root["nodes"], inner, depth + 1);
      }
    }
    file_ = saved_file;
    dir_ = saved_dir;
  }

  void expand_foreach(const YAML::Node& item, const Scope& scope, int depth) {
    check_keys(item, kForeachKeys, "foreach");
    const auto loops = item["foreach"];
    if (!loops.IsMap() || loops.size() == 0) {
      diag_.add("'foreach' must map each loop variable to a non-empty list", at(loops));
      return;
    }
    std::vector<std::pair<std::string, json>> axes;
    for (const auto& kv : loops) {
      const std::string var = kv.first.Scalar();
      json values = to_json(kv.second, scope);
      if (!values.is_array()) {
        diag_.add("foreach variable '" + var + "' must be a list, got " + std::string(values.type_name()), at(kv.second));
        return;
      }
      if (values.empty()) {
        diag_.add("foreach variable '" + var + "' is an empty list: nothing to instantiate", at(kv.second));
        return;
      }
      axes.emplace_back(var, std::move(values));
    }
    if (!item["nodes"] && !item["include"]) {
      diag_.add("'foreach' needs a 'nodes' list or an 'include' to repeat", at(item));
      return;
    }
    // Cartesian product, first key outermost.
    std::vector<size_t> index(axes.size(), 0);
    while (true) {
      Scope inner = scope;
      for (size_t a = 0; a < axes.size(); ++a) inner[axes[a].first] = axes[a].second[index[a]];
      if (item["nodes"])
        expand_nodes(item["nodes"], with_scope(item, inner), depth);
      else
        expand_include(item, inner, depth);
      size_t a = axes.size();
      while (a > 0) {
        --a;
        if (++index[a] < axes[a].second.size()) break;
        index[a] = 0;
        if (a == 0) return;
      }
      if (axes.empty()) return;
    }
  }

  bool parse(const std::string& text, YAML::Node& root) {
    try {
      root = YAML::Load(text);
      return true;
    } catch (const YAML::Exception& e) {
      const SourceLocation where{file_, e.mark.is_null() ? 0 : e.mark.line + 1,
                                 e.mark.is_null() ? 0 : e.mark.column + 1};
      diag_.add("YAML syntax error: " + e.msg, where);
      return false;
    }
  }

  // The run's seed: --seed S, else the graph's param `seed` (the file's value or --set seed=S),
  // which --seed sets too. Both on one command line would leave one of them unused: an error.
  void apply_seed(const LoadOptions& options, Scope& scope,
                  const std::vector<std::pair<std::string, SourceLocation>>& param_order) {
    const auto set = std::find_if(options.overrides.begin(), options.overrides.end(),
                                  [](const auto& o) { return o.first == "seed"; });
    const bool set_seed = set != options.overrides.end() && scope.count("seed");
    if (options.seed) {
      if (set_seed)
        diag_.add("--seed " + std::to_string(*options.seed) + " and --set seed=" + set->second +
                      ": give the seed once",
                  {"command line", 0, 0});
      spec_.seed = *options.seed;
      if (scope.count("seed")) scope["seed"] = *options.seed;
      return;
    }
    if (set_seed) {  // parsed as --seed is, not as YAML: a seed past 2^63 is still a whole number
      if (const auto value = parse_seed(set->second)) {
        spec_.seed = *value;
        scope["seed"] = *value;
      } else {
        diag_.add("--set seed=" + set->second + ": expected " + kSeedRange, {"command line", 0, 0});
      }
      return;
    }
    const auto it = scope.find("seed");
    if (it == scope.end()) return;
    if (it->second.is_number_unsigned() || (it->second.is_number_integer() && it->second.get<int64_t>() >= 0)) {
      spec_.seed = it->second.get<uint64_t>();
      return;
    }
    const auto where = std::find_if(param_order.begin(), param_order.end(),
                                    [](const auto& p) { return p.first == "seed"; });
    diag_.add("param 'seed': expected " + std::string(kSeedRange) + ", got " + it->second.dump(),
              where != param_order.end() ? where->second : SourceLocation{file_, 0, 0});
  }

  void load(const std::string& text, const std::string& file, const LoadOptions& options) {
    file_ = file;
    dir_ = fs::path(file).parent_path().string();
    if (dir_.empty()) dir_ = ".";
    spec_.file = file;
    spec_.text = text;
    YAML::Node root;
    if (!parse(text, root)) return;
    if (!root.IsMap()) {
      diag_.add("a graph file must be a mapping with at least 'graph' and 'nodes'", at(root));
      return;
    }
    check_keys(root, kTopKeys, "top-level");

    Scope scope;
    std::vector<std::pair<std::string, SourceLocation>> param_order;
    if (const auto params = root["params"]) {
      if (!params.IsMap()) {
        diag_.add("'params' must be a mapping of name: value", at(params));
      } else {
        for (const auto& kv : params) {
          scope[kv.first.Scalar()] = to_json(kv.second, {});
          param_order.emplace_back(kv.first.Scalar(), at(kv.first));
        }
      }
    }
    std::vector<std::string> known;
    for (const auto& [k, v] : scope) known.push_back(k);
    for (const auto& [name, text_value] : options.overrides) {
      if (!scope.count(name)) {
        diag_.add("--set " + name + "=" + text_value + ": the graph has no param '" + name + "'" +
                      did_you_mean(name, known),
                  {"command line", 0, 0});
        continue;
      }
      YAML::Node parsed;
      try {
        parsed = YAML::Load(text_value);
      } catch (const YAML::Exception& e) {
        diag_.add("--set " + name + "=" + text_value + ": not a valid YAML value: " + e.msg, {"command line", 0, 0});
        continue;
      }
      scope[name] = parsed.IsNull() ? json(text_value) : to_json(parsed, {});
    }
    apply_seed(options, scope, param_order);
    for (const auto& [name, where] : param_order) spec_.params[name] = scope[name];

    if (const auto name = root["graph"])
      spec_.name = to_string(name, scope, "graph");
    else
      diag_.add("missing top-level key 'graph' (the graph's name)", at(root));
    if (const auto d = root["description"]) spec_.description = to_string(d, scope, "description");
    if (const auto hal = root["hal"]) {
      spec_.hal = to_json(hal, scope);
      if (!spec_.hal.is_object()) diag_.add("hal: expected a mapping such as {binding: sim}", at(hal));
    }
    if (options.hal_binding && spec_.hal.is_object()) spec_.hal["binding"] = *options.hal_binding;
    if (const auto nodes = root["nodes"])
      expand_nodes(nodes, scope, 0);
    else
      diag_.add("missing top-level key 'nodes'", at(root));
  }

 private:
  Diagnostics& diag_;
  GraphSpec& spec_;
  std::string file_;
  std::string dir_;
  int substitution_failures_ = 0;
};

}  // namespace

GraphSpec load_graph_text(const std::string& text, const std::string& file_name, const LoadOptions& options,
                          Diagnostics& diagnostics) {
  GraphSpec spec;
  Expander(diagnostics, spec).load(text, file_name, options);
  return spec;
}

std::optional<uint64_t> parse_seed(const std::string& text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || at != end) return std::nullopt;
  return value;
}

GraphSpec load_graph_file(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics) {
  bool ok = false;
  const std::string text = read_text(path, ok);
  if (!ok) {
    diagnostics.add("cannot read graph file '" + path + "'", {path, 0, 0});
    return {};
  }
  return load_graph_text(text, path, options, diagnostics);
}

std::filesystem::path GraphSpec::dir() const {
  const std::filesystem::path d = std::filesystem::path(file).parent_path();
  return d.empty() ? std::filesystem::path(".") : d;
}

nlohmann::json GraphSpec::expanded() const {
  json nodes_json = json::array();
  for (const auto& n : nodes) {
    json p = json::object(), in = json::object(), out = json::object();
    for (const auto& e : n.params) p[e.name] = e.value;
    for (const auto& w : n.inputs) {
      json one = w.filter ? json{{"stream", w.stream}, {"where", w.filter->to_json()}} : json(w.stream);
      if (!in.contains(w.port)) in[w.port] = one;
      else if (in[w.port].is_array()) in[w.port].push_back(one);
      else in[w.port] = json::array({in[w.port], one});
    }
    for (const auto& w : n.outputs) out[w.port] = w.stream;
    nodes_json.push_back({{"id", n.id}, {"type", n.type}, {"params", p}, {"inputs", in}, {"outputs", out}});
  }
  return {{"graph", name}, {"description", description}, {"params", params},
          {"hal", hal},    {"seed", seed},               {"nodes", nodes_json}};
}

bool WireFilter::matches(const Metadata* meta) const {
  for (const auto& [field, values] : fields) {
    std::string have;
    if (meta) {
      if (field == "object") have = meta->object;
      else if (field == "trial") have = std::to_string(meta->trial);
      else if (field == "behaviour") have = meta->behaviour;
      else if (field == "block") have = meta->block;
      else if (field == "modality") have = meta->modality;
    }
    if (std::find(values.begin(), values.end(), have) == values.end()) return false;
  }
  return true;
}

nlohmann::json WireFilter::to_json() const {
  json out = json::object();
  for (const auto& [field, values] : fields) out[field] = values.size() == 1 ? json(values[0]) : json(values);
  return out;
}

void Diagnostics::add(std::string message, SourceLocation where) {
  for (const auto& e : errors_)
    if (e.message() == message && e.where().file == where.file && e.where().line == where.line &&
        e.where().column == where.column)
      return;
  errors_.emplace_back(std::move(message), std::move(where));
}

std::string Diagnostics::to_string() const {
  std::string out;
  for (const auto& e : errors_) out += e.to_string() + "\n";
  return out;
}

}  // namespace grounded
