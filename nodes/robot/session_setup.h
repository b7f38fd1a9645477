// What hal.Session's params make of a session: the protocol and the options, and the check of
// them at validation. Shared by the node and by its replay check (session_replay_node.cc), so a
// replay builds the session exactly as the node would with the replaying graph's params.
#pragma once
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/contract.h"
#include "engine/suggest.h"
#include "hal/session/session.h"

namespace grounded::robot {

struct SessionSetup {
  hal::Protocol protocol;
  hal::SessionOptions options;
};

// The protocol that hal.Session's params name, with the node's subsets of objects and blocks and
// its grasp assist setting in place of the protocol file's. input_path resolves a protocol file
// as Context::input_path does.
// Throws std::invalid_argument for a protocol that does not load.
inline hal::Protocol session_protocol(const nlohmann::json& params,
                                      const std::function<std::filesystem::path(const std::string&)>& input_path) {
  const auto name = params.at("protocol").get<std::string>();
  hal::Protocol p = hal::names_a_file(name) ? hal::load_protocol(input_path(name).string()) : hal::load_shipped_protocol(name);
  // A subset given to the node is the node's param, not the protocol file's field.
  const auto objects = params.at("objects").get<std::vector<std::string>>();
  if (!objects.empty()) p.objects = objects, p.select_line = 0;
  const auto blocks = params.at("blocks").get<std::vector<std::string>>();
  if (!blocks.empty()) p.blocks = blocks, p.blocks_line = 0;
  const auto assist = params.at("grasp_assist").get<std::string>();
  if (assist != "protocol") p.grasp_assist = assist == "on";
  return p;
}

// params: hal.Session's params, defaults filled; node_seed is Context::seed() (used when the
// `seed` param is -1). Throws std::invalid_argument for a bad protocol or behaviour param.
inline SessionSetup session_setup(const nlohmann::json& params,
                                  const std::function<std::filesystem::path(const std::string&)>& input_path,
                                  std::uint64_t node_seed) {
  SessionSetup s;
  s.protocol = session_protocol(params, input_path);
  const auto seed = params.at("seed").get<std::int64_t>();
  s.options.seed = seed >= 0 ? std::uint64_t(seed) : node_seed;
  s.options.trials = int(params.at("trials").get<std::int64_t>());
  s.options.sensor_noise = params.at("noise").get<bool>();
  s.options.behaviour_params = params.at("behaviour_params").get<std::vector<std::string>>();
  return s;
}

// hal.Session's check at validation (Contract::check_params): what can be known of a session
// without starting it. The protocol loads, its objects and blocks exist, every behaviour field
// is known. A name from the protocol file is the `protocol` param's fault; one the node's own
// subset gave is that param's.
inline std::vector<ParamProblem> check_session_params(const nlohmann::json& params, const ParamCheckEnv& env) {
  std::vector<ParamProblem> out;
  hal::Protocol p;
  try {
    p = session_protocol(params, [&](const std::string& f) { return env.input_path(f); });
  } catch (const std::exception& e) {
    return {{"protocol", e.what()}};
  }
  // The message names its place (the protocol file, the param); the report names the param.
  const auto without = [](const std::string& what, const std::string& place) {
    return what.rfind(place, 0) == 0 ? what.substr(place.size()) : what;
  };
  const auto subset_problem = [&](const char* subset, const char* field, const std::string& what) {
    if (params.at(subset).empty()) return ParamProblem{"protocol", what};
    return ParamProblem{subset, without(what, hal::protocol_where(p, 0, field))};
  };
  try {
    hal::session_objects(p);
  } catch (const std::exception& e) {
    out.push_back(subset_problem("objects", hal::kObjectsSubsetField, e.what()));
  }
  try {
    hal::session_blocks(p);
  } catch (const std::exception& e) {
    out.push_back(subset_problem("blocks", hal::kBlocksSubsetField, e.what()));
  }
  // No trial at all would reach the graph's first learner as an empty data set, whose error
  // names that node rather than the count.
  if (params.at("trials").get<std::int64_t>() == 0)
    out.push_back({"trials", "0 interactions per object: a session needs at least 1 (-1: the protocol's)"});
  // Every bad assignment, not only the first; a misspelt field gets the nearest names rather
  // than all of them (docs/hal.md lists them).
  const auto fields = hal::behaviour_param_names();
  hal::BehaviourParams ignored;
  for (const auto& a : params.at("behaviour_params").get<std::vector<std::string>>()) {
    const auto eq = a.find('=');
    const std::string field = a.substr(0, eq);
    if (eq != std::string::npos && std::find(fields.begin(), fields.end(), field) == fields.end()) {
      const std::string near = did_you_mean(field, fields);
      out.push_back({"behaviour_params", "'" + a + "': unknown behaviour field '" + field + "'" +
                                             (near.empty() ? " (the fields: docs/hal.md)" : near)});
      continue;
    }
    try {
      hal::set_behaviour_param(ignored, a);
    } catch (const std::exception& e) {
      out.push_back({"behaviour_params", without(e.what(), "behaviour_params: ")});
    }
  }
  return out;
}

}  // namespace grounded::robot
