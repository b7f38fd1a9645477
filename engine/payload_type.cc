#include "engine/payload_type.h"

#include <cstdio>
#include <cstdlib>

namespace grounded {

PayloadTypeRegistry& PayloadTypeRegistry::instance() {
  static PayloadTypeRegistry registry;
  return registry;
}

const PayloadType& PayloadTypeRegistry::add(PayloadType type) {
  for (const auto& existing : types_) {
    if (existing->name == type.name) {
      if (existing->cpp_type != type.cpp_type) {
        std::fprintf(stderr, "grounded: payload type '%s' registered for two different C++ types\n",
                     type.name.c_str());
        std::abort();
      }
      return *existing;
    }
  }
  types_.push_back(std::make_unique<PayloadType>(std::move(type)));
  return *types_.back();
}

const PayloadType* PayloadTypeRegistry::find(std::string_view name) const {
  for (const auto& t : types_)
    if (t->name == name) return t.get();
  return nullptr;
}

const PayloadType* PayloadTypeRegistry::find(std::type_index cpp_type) const {
  for (const auto& t : types_)
    if (t->cpp_type == cpp_type) return t.get();
  return nullptr;
}

std::vector<std::string> PayloadTypeRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t->name);
  return out;
}

const PayloadType& payload_type_of(std::type_index cpp_type) {
  const PayloadType* t = PayloadTypeRegistry::instance().find(cpp_type);
  if (!t) {
    std::fprintf(stderr, "grounded: C++ type %s used on a stream but never registered with GROUNDED_REGISTER_TYPE\n",
                 cpp_type.name());
    std::abort();
  }
  return *t;
}

}  // namespace grounded
