// A node type's contract: its typed ports and typed parameters. One contract
// feeds graph validation, `grounded nodes --describe` and the docs, so what a
// node declares here is all a user needs to wire it.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grounded {

struct PortSpec {
  std::string name;
  std::string type;  // a registered payload type name
  std::string doc;
  bool optional = false;  // an input that may be left unwired
  bool many = false;      // an input wired to a list of streams (Context::input_count)
};

enum class ParamKind { Int, Float, Bool, String, Enum, IntList, FloatList, StringList, Any };
const char* param_kind_name(ParamKind kind);

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Float;
  std::optional<nlohmann::json> default_value;  // none = required
  std::optional<double> min, max;               // inclusive, numbers and list elements
  std::vector<std::string> choices;             // Enum only
  std::string doc;

  bool required() const { return !default_value.has_value(); }
};

// A check of a node's params beyond their kinds and ranges: the names a node resolves itself (a
// protocol file, the objects in it, behaviour fields), or a param that goes with an optional
// input. Validation runs it on every node whose params passed the declared checks, once the
// streams are resolved, so `grounded validate` finds a misspelt name and `run` stops before any
// node opens; each problem is reported at the param's line.
struct ParamProblem {
  std::string param;   // the declared param at fault
  std::string reason;
};
// A path a user gave for a node to read: as given if absolute, else under the graph file's folder
// (Context::input_path, ParamCheckEnv::input_path).
std::filesystem::path input_path(const std::filesystem::path& graph_dir, const std::string& path);
struct ParamCheckEnv {
  std::filesystem::path graph_dir;  // Context::input_path's base
  std::vector<std::string> wired_inputs;  // the node's inputs that a stream feeds
  std::filesystem::path input_path(const std::string& path) const;  // as Context::input_path
  bool wired(const std::string& input) const;                         // as Context::wired
};
// `params` holds every declared param, defaults filled in. A check that throws is reported as
// a problem of the node.
using ParamsCheck = std::function<std::vector<ParamProblem>(const nlohmann::json& params, const ParamCheckEnv& env)>;

// The usual body of a check: run the parser that open() will run; what it throws is `param`'s
// problem (appended to `out`).
template <class Parse>
void check_parse(std::vector<ParamProblem>& out, const std::string& param, Parse&& parse) {
  try {
    parse();
  } catch (const std::exception& e) {
    out.push_back({param, e.what()});
  }
}

class Contract {
 public:
  Contract(std::string type, std::string summary) : type_(std::move(type)), summary_(std::move(summary)) {}

  Contract& input(std::string name, std::string type, std::string doc);
  Contract& optional_input(std::string name, std::string type, std::string doc);
  Contract& output(std::string name, std::string type, std::string doc);
  // An input wired to one or more streams, as a list (`inputs: {in: [a, b]}`) or with a
  // `*` pattern over the graph's streams (`inputs: {in: ["labels_*"]}`, matches in name order).
  Contract& input_many(std::string name, std::string type, std::string doc);

  // Parameters. `std::nullopt` as default makes the parameter required.
  Contract& param_int(std::string name, std::optional<int64_t> def, std::string doc,
                      std::optional<double> min = {}, std::optional<double> max = {});
  Contract& param_float(std::string name, std::optional<double> def, std::string doc,
                        std::optional<double> min = {}, std::optional<double> max = {});
  Contract& param_bool(std::string name, std::optional<bool> def, std::string doc);
  Contract& param_string(std::string name, std::optional<std::string> def, std::string doc);
  Contract& param_enum(std::string name, std::vector<std::string> choices, std::optional<std::string> def,
                       std::string doc);
  Contract& param_list(std::string name, ParamKind list_kind, std::optional<nlohmann::json> def, std::string doc,
                       std::optional<double> min = {}, std::optional<double> max = {});
  Contract& param_any(std::string name, std::optional<nlohmann::json> def, std::string doc);
  // The node's own checks of its params (ParamsCheck); each call adds one, run in order.
  Contract& check_params(ParamsCheck check);
  // A common one: int param `high` must not be below int param `low` (k_min..k_max).
  Contract& check_not_below(std::string high, std::string low);

  const std::string& type() const { return type_; }
  const std::string& summary() const { return summary_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  const std::vector<ParamsCheck>& params_checks() const { return params_checks_; }

  const PortSpec* find_input(std::string_view name) const;
  const PortSpec* find_output(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;

  bool is_source() const { return inputs_.empty(); }
  // eval.* nodes are the only ones allowed to read ground truth.
  bool is_evaluation() const { return type_.rfind("eval.", 0) == 0; }

  // The stable machine-readable form of `grounded nodes --describe --json`.
  nlohmann::json to_json() const;

 private:
  Contract& add_param(ParamSpec spec);

  std::string type_;
  std::string summary_;
  std::vector<PortSpec> inputs_;
  std::vector<PortSpec> outputs_;
  std::vector<ParamSpec> params_;
  std::vector<ParamsCheck> params_checks_;
};

}  // namespace grounded
