#include "sim/world/yaml_fields.h"

#include <cmath>
#include <stdexcept>

namespace grounded::sim {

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

}  // namespace grounded::sim
