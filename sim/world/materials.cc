#include "sim/world/materials.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/world/yaml_fields.h"

namespace grounded::sim {
ContactSurface combine(const Material& a, const Material& b) {
  ContactSurface s;
  s.mu = std::sqrt(a.friction * b.friction);
  s.restitution = std::min(a.restitution, b.restitution);
  s.kp = 1.0 / (1.0 / a.stiffness + 1.0 / b.stiffness);
  s.kd = a.damping + b.damping;
  return s;
}

MaterialTable MaterialTable::load(const std::string& path) {
  const YAML::Node root = yaml_load_file(path, "materials");
  if (!root.IsMap() || !root["materials"] || !root["materials"].IsMap())
    throw std::invalid_argument(path + ": missing map 'materials'");
  yaml_known_keys(root, path, "materials file", {"description", "materials"});
  MaterialTable table;
  for (const auto& entry : root["materials"]) {
    Material m;
    m.name = entry.first.as<std::string>();
    const YAML::Node& n = entry.second;
    const std::string what = "material '" + m.name + "'";
    const std::string where = yaml_where(path, entry.first, what);
    if (!n.IsMap()) throw std::invalid_argument(where + ": expected a mapping of the material's fields");
    yaml_known_keys(n, path, what, {"friction", "restitution", "density", "stiffness", "damping", "sound"});
    yaml_known_keys(n["sound"], path, what + ", sound", {"f0_hz", "damping", "gain", "modes"});
    m.friction = yaml_positive(n, where, "friction", true);
    m.restitution = yaml_positive(n, where, "restitution", true);
    if (m.restitution > 1) throw std::invalid_argument(where + ": field 'restitution' must be <= 1");
    m.density = yaml_positive(n, where, "density", false);
    m.stiffness = yaml_positive(n, where, "stiffness", false);
    m.damping = yaml_positive(n, where, "damping", false);
    if (!n["sound"]) throw std::invalid_argument(where + ": missing field 'sound'");
    const std::string swhere = where + ", sound";
    m.sound.f0_hz = yaml_positive(n["sound"], swhere, "f0_hz", false);
    m.sound.damping = yaml_positive(n["sound"], swhere, "damping", false);
    m.sound.gain = yaml_positive(n["sound"], swhere, "gain", true);
    m.sound.modes = static_cast<int>(yaml_positive(n["sound"], swhere, "modes", false));
    table.add(std::move(m));
  }
  return table;
}

MaterialTable MaterialTable::load_default() { return load(sim_data_path("materials.yaml")); }

const Material& MaterialTable::get(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) throw std::invalid_argument("unknown material '" + name + "'");
  return it->second;
}

std::string sim_data_path(const std::string& relative) {
  return std::string(GROUNDED_SIM_DATA_DIR) + "/" + relative;
}

}  // namespace grounded::sim
