#include "engine/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace grounded {

NodeRegistry& NodeRegistry::instance() {
  static NodeRegistry registry;
  return registry;
}

void NodeRegistry::add(NodeType type) {
  if (find(type.contract.type())) {
    std::fprintf(stderr, "grounded: node type '%s' registered twice\n", type.contract.type().c_str());
    std::abort();
  }
  types_.push_back(std::make_unique<NodeType>(std::move(type)));
}

const NodeType* NodeRegistry::find(std::string_view type) const {
  for (const auto& t : types_)
    if (t->contract.type() == type) return t.get();
  return nullptr;
}

std::vector<std::string> NodeRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t->contract.type());
  std::sort(out.begin(), out.end());
  return out;
}

Status load_plugin(const std::string& path) {
  // RTLD_NOW: an unresolved symbol is reported here, not mid-run.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) return Error("cannot load plugin '" + path + "': " + dlerror());
  return {};  // kept loaded for the life of the process
}

}  // namespace grounded
