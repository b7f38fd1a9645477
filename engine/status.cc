#include "engine/status.h"

namespace grounded {

std::string SourceLocation::to_string() const {
  if (file.empty()) return {};
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

std::string Error::to_string() const {
  if (where_.known()) return where_.to_string() + ": error: " + message_;
  return "error: " + message_;
}

}  // namespace grounded
