#include "sim/world/materials.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grounded::sim {
namespace {

double positive(const YAML::Node& node, const std::string& where, const char* key, bool allow_zero) {
  if (!node[key]) throw std::invalid_argument(where + ": missing field '" + key + "'");
  double v = 0;
  try {
    v = node[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' is not a number");
  }
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    throw std::invalid_argument(where + ": field '" + key + "' must be " +
                                (allow_zero ? "non-negative" : "positive") + ", got " + std::to_string(v));
  return v;
}

}  // namespace

ContactSurface combine(const Material& a, const Material& b) {
  ContactSurface s;
  s.mu = std::sqrt(a.friction * b.friction);
  s.restitution = std::min(a.restitution, b.restitution);
  s.kp = 1.0 / (1.0 / a.stiffness + 1.0 / b.stiffness);
  s.kd = a.damping + b.damping;
  return s;
}

MaterialTable MaterialTable::load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("materials file '" + path + "': " + e.what());
  }
  if (!root["materials"] || !root["materials"].IsMap())
    throw std::invalid_argument("materials file '" + path + "': missing map 'materials'");
  MaterialTable table;
  for (const auto& entry : root["materials"]) {
    Material m;
    m.name = entry.first.as<std::string>();
    const YAML::Node& n = entry.second;
    const std::string where = "materials file '" + path + "', material '" + m.name + "'";
    m.friction = positive(n, where, "friction", true);
    m.restitution = positive(n, where, "restitution", true);
    if (m.restitution > 1) throw std::invalid_argument(where + ": field 'restitution' must be <= 1");
    m.density = positive(n, where, "density", false);
    m.stiffness = positive(n, where, "stiffness", false);
    m.damping = positive(n, where, "damping", false);
    if (!n["sound"]) throw std::invalid_argument(where + ": missing field 'sound'");
    const std::string swhere = where + ", sound";
    m.sound.f0_hz = positive(n["sound"], swhere, "f0_hz", false);
    m.sound.damping = positive(n["sound"], swhere, "damping", false);
    m.sound.gain = positive(n["sound"], swhere, "gain", true);
    m.sound.modes = static_cast<int>(positive(n["sound"], swhere, "modes", false));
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
