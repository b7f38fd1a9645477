// Reading checked fields of the simulation's data files (materials, objects, blocks): every
// failure is a std::invalid_argument that starts with the place, "FILE:LINE: what" (`where`, made
// by yaml_where), and names the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>

namespace grounded::sim {

// "a, b, c": the valid names, for a message about one that is not.
template <class Names>
std::string listed(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// The file's YAML, or std::invalid_argument "FILE: cannot read the KIND file" / "FILE:LINE: what
// the parser says" (the data files, materials and protocols all load through here).
YAML::Node yaml_load_file(const std::string& path, const std::string& kind);

// "FILE:LINE: what" for an entry of a data file (LINE 1-based; "FILE: what" where yaml-cpp knows
// no line), the prefix of every message about that entry.
std::string yaml_where(const std::string& file, const YAML::Node& at, const std::string& what);

// A finite number >= 0 (allow_zero) or > 0.
double yaml_positive(const YAML::Node& node, const std::string& where, const char* key, bool allow_zero = false);

// The field as a string (a scalar), or the message "missing field" / "must be text".
std::string yaml_text(const YAML::Node& node, const std::string& where, const char* key);

// node[key] as T, or "WHERE: field 'KEY' must be WHAT" (a missing key is the caller's to check).
template <class T>
T yaml_as(const YAML::Node& node, const std::string& where, const char* key, const char* what);

// Every key of the mapping `node` is one of `keys`, or "FILE:LINE: what: unknown field 'k' (the
// fields: ...)" at the line of the first one that is not: a misspelt optional field would
// otherwise be silently left at its default.
void yaml_known_keys(const YAML::Node& node, const std::string& file, const std::string& what,
                     std::initializer_list<const char*> keys);

}  // namespace grounded::sim
