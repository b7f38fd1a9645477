// What hal.Session's params make of a session: the protocol and the options. Shared by the node
// and by its replay check (session_replay_node.cc), so a replay builds the session exactly as
// the node would with the replaying graph's params.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/session/session.h"

namespace grounded::robot {

struct SessionSetup {
  hal::Protocol protocol;
  hal::SessionOptions options;
};

// params: hal.Session's params, defaults filled; input_path resolves a protocol file as
// Context::input_path does; node_seed is Context::seed() (used when the `seed` param is -1).
// Throws std::invalid_argument for a bad protocol or behaviour param.
inline SessionSetup session_setup(const nlohmann::json& params,
                                  const std::function<std::filesystem::path(const std::string&)>& input_path,
                                  std::uint64_t node_seed) {
  SessionSetup s;
  const auto name = params.at("protocol").get<std::string>();
  s.protocol = hal::names_a_file(name) ? hal::load_protocol(input_path(name).string()) : hal::load_shipped_protocol(name);
  // A subset given to the node is the node's param, not the protocol file's field.
  const auto objects = params.at("objects").get<std::vector<std::string>>();
  if (!objects.empty()) s.protocol.objects = objects, s.protocol.select_line = 0;
  const auto blocks = params.at("blocks").get<std::vector<std::string>>();
  if (!blocks.empty()) s.protocol.blocks = blocks, s.protocol.blocks_line = 0;
  const auto seed = params.at("seed").get<std::int64_t>();
  s.options.seed = seed >= 0 ? std::uint64_t(seed) : node_seed;
  s.options.trials = int(params.at("trials").get<std::int64_t>());
  s.options.sensor_noise = params.at("noise").get<bool>();
  s.options.behaviours = hal::behaviour_params(params.at("behaviour_params").get<std::vector<std::string>>());
  return s;
}

}  // namespace grounded::robot
