#include "engine/contract.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace grounded {

const char* param_kind_name(ParamKind kind) {
  switch (kind) {
    case ParamKind::Int: return "int";
    case ParamKind::Float: return "float";
    case ParamKind::Bool: return "bool";
    case ParamKind::String: return "string";
    case ParamKind::Enum: return "enum";
    case ParamKind::IntList: return "list<int>";
    case ParamKind::FloatList: return "list<float>";
    case ParamKind::StringList: return "list<string>";
    case ParamKind::Any: return "any";
  }
  return "?";
}

Contract& Contract::input(std::string name, std::string type, std::string doc) {
  inputs_.push_back({std::move(name), std::move(type), std::move(doc), false});
  return *this;
}
Contract& Contract::optional_input(std::string name, std::string type, std::string doc) {
  inputs_.push_back({std::move(name), std::move(type), std::move(doc), true});
  return *this;
}
Contract& Contract::input_many(std::string name, std::string type, std::string doc) {
  inputs_.push_back({std::move(name), std::move(type), std::move(doc), false, true});
  return *this;
}
Contract& Contract::output(std::string name, std::string type, std::string doc) {
  outputs_.push_back({std::move(name), std::move(type), std::move(doc), false});
  return *this;
}

std::filesystem::path input_path(const std::filesystem::path& graph_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : graph_dir / p;
}

std::filesystem::path ParamCheckEnv::input_path(const std::string& path) const {
  return grounded::input_path(graph_dir, path);
}

bool ParamCheckEnv::wired(const std::string& input) const {
  return std::find(wired_inputs.begin(), wired_inputs.end(), input) != wired_inputs.end();
}

Contract& Contract::check_params(ParamsCheck check) {
  params_checks_.push_back(std::move(check));
  return *this;
}

Contract& Contract::check_not_below(std::string high, std::string low) {
  return check_params([high = std::move(high), low = std::move(low)](const nlohmann::json& params, const ParamCheckEnv&) {
    std::vector<ParamProblem> out;
    const auto hi = params.at(high).get<std::int64_t>(), lo = params.at(low).get<std::int64_t>();
    if (hi < lo)
      out.push_back({high, std::to_string(hi) + " is below " + low + " (" + std::to_string(lo) + ")"});
    return out;
  });
}

Contract& Contract::add_param(ParamSpec spec) {
  if (find_param(spec.name)) {
    std::fprintf(stderr, "grounded: node type %s declares parameter '%s' twice\n", type_.c_str(), spec.name.c_str());
    std::abort();
  }
  params_.push_back(std::move(spec));
  return *this;
}

Contract& Contract::param_int(std::string name, std::optional<int64_t> def, std::string doc,
                              std::optional<double> min, std::optional<double> max) {
  ParamSpec p{std::move(name), ParamKind::Int, {}, min, max, {}, std::move(doc)};
  if (def) p.default_value = *def;
  return add_param(std::move(p));
}
Contract& Contract::param_float(std::string name, std::optional<double> def, std::string doc,
                                std::optional<double> min, std::optional<double> max) {
  ParamSpec p{std::move(name), ParamKind::Float, {}, min, max, {}, std::move(doc)};
  if (def) p.default_value = *def;
  return add_param(std::move(p));
}
Contract& Contract::param_bool(std::string name, std::optional<bool> def, std::string doc) {
  ParamSpec p{std::move(name), ParamKind::Bool, {}, {}, {}, {}, std::move(doc)};
  if (def) p.default_value = *def;
  return add_param(std::move(p));
}
Contract& Contract::param_string(std::string name, std::optional<std::string> def, std::string doc) {
  ParamSpec p{std::move(name), ParamKind::String, {}, {}, {}, {}, std::move(doc)};
  if (def) p.default_value = *def;
  return add_param(std::move(p));
}
Contract& Contract::param_enum(std::string name, std::vector<std::string> choices, std::optional<std::string> def,
                               std::string doc) {
  ParamSpec p{std::move(name), ParamKind::Enum, {}, {}, {}, std::move(choices), std::move(doc)};
  if (def) p.default_value = *def;
  return add_param(std::move(p));
}
Contract& Contract::param_list(std::string name, ParamKind list_kind, std::optional<nlohmann::json> def,
                               std::string doc, std::optional<double> min, std::optional<double> max) {
  ParamSpec p{std::move(name), list_kind, std::move(def), min, max, {}, std::move(doc)};
  return add_param(std::move(p));
}
Contract& Contract::param_any(std::string name, std::optional<nlohmann::json> def, std::string doc) {
  ParamSpec p{std::move(name), ParamKind::Any, std::move(def), {}, {}, {}, std::move(doc)};
  return add_param(std::move(p));
}

const PortSpec* Contract::find_input(std::string_view name) const {
  for (const auto& p : inputs_)
    if (p.name == name) return &p;
  return nullptr;
}
const PortSpec* Contract::find_output(std::string_view name) const {
  for (const auto& p : outputs_)
    if (p.name == name) return &p;
  return nullptr;
}
const ParamSpec* Contract::find_param(std::string_view name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

nlohmann::json Contract::to_json() const {
  auto ports = [](const std::vector<PortSpec>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& p : list) {
      nlohmann::json j{{"name", p.name}, {"type", p.type}, {"doc", p.doc}};
      if (p.optional) j["optional"] = true;
      if (p.many) j["many"] = true;
      out.push_back(std::move(j));
    }
    return out;
  };
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : params_) {
    nlohmann::json j{{"name", p.name},
                     {"type", param_kind_name(p.kind)},
                     {"default", p.default_value ? *p.default_value : nlohmann::json()},
                     {"min", p.min ? nlohmann::json(*p.min) : nlohmann::json()},
                     {"max", p.max ? nlohmann::json(*p.max) : nlohmann::json()},
                     {"doc", p.doc}};
    if (p.required()) j["required"] = true;
    if (!p.choices.empty()) j["choices"] = p.choices;
    params.push_back(std::move(j));
  }
  return {{"type", type_}, {"summary", summary_}, {"inputs", ports(inputs_)}, {"outputs", ports(outputs_)},
          {"params", params}};
}

}  // namespace grounded
