#include "engine/replay_check.h"

#include <memory>

namespace grounded {
namespace {

std::map<std::string, ReplayChecker, std::less<>>& registry() {
  static std::map<std::string, ReplayChecker, std::less<>> checkers;
  return checkers;
}

}  // namespace

void register_replay_checker(std::string node_type, ReplayChecker checker) {
  registry()[std::move(node_type)] = std::move(checker);
}

const ReplayChecker* find_replay_checker(std::string_view node_type) {
  const auto& r = registry();
  const auto it = r.find(node_type);
  return it == r.end() ? nullptr : &it->second;
}

}  // namespace grounded
