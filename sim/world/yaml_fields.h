// Reading checked fields of the simulation's data files (materials, objects): every failure is a
// std::invalid_argument naming the place (`where`) and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace grounded::sim {

// A finite number >= 0 (allow_zero) or > 0.
double yaml_positive(const YAML::Node& node, const std::string& where, const char* key, bool allow_zero = false);

}  // namespace grounded::sim
