#include "sim/world/yaml_fields.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace grounded::sim {

YAML::Node yaml_load_file(const std::string& path, const std::string& kind) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot read the " + kind + " file");
  } catch (const YAML::Exception& e) {
    const std::string line = e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : "";
    throw std::invalid_argument(path + line + ": " + e.msg);
  }
}

std::string yaml_where(const std::string& file, const YAML::Node& at, const std::string& what) {
  const int line = at.IsDefined() ? at.Mark().line : -1;
  return file + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": " + what;
}

double yaml_positive(const YAML::Node& node, const std::string& where, const char* key, bool allow_zero) {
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

std::string yaml_text(const YAML::Node& node, const std::string& where, const char* key) {
  if (!node[key]) throw std::invalid_argument(where + ": missing field '" + key + "'");
  if (!node[key].IsScalar()) throw std::invalid_argument(where + ": field '" + key + "' must be text");
  return node[key].as<std::string>();
}

template <class T>
T yaml_as(const YAML::Node& node, const std::string& where, const char* key, const char* what) {
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' must be " + what);
  }
}
template bool yaml_as<bool>(const YAML::Node&, const std::string&, const char*, const char*);
template int yaml_as<int>(const YAML::Node&, const std::string&, const char*, const char*);
template std::vector<std::string> yaml_as<std::vector<std::string>>(const YAML::Node&, const std::string&,
                                                                    const char*, const char*);

void yaml_known_keys(const YAML::Node& node, const std::string& file, const std::string& what,
                     std::initializer_list<const char*> keys) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    bool known = false;
    for (const char* key : keys) known = known || k == key;
    if (known) continue;
    throw std::invalid_argument(yaml_where(file, kv.first, what) + ": unknown field '" + k + "' (the fields: " +
                                listed(keys) + ")");
  }
}

}  // namespace grounded::sim
