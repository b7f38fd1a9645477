// Named payload types. Every C++ type that travels on a stream is registered
// once under a stable name ("Matrix", "Labels", ...); the graph loader checks
// connections by these names and the record/replay log stores them.
//
// Registration happens from static initialisers (GROUNDED_REGISTER_TYPE), so
// lookups are safe from main() on. The registry is the engine's only global
// mutable state besides the node registry; it is written before main and by
// plugin loading, and only read while a graph runs.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/status.h"

namespace grounded {

struct PayloadType {
  std::string name;
  std::type_index cpp_type = typeid(void);
  // Ground truth (object labels, true poses) may only be consumed by eval.*
  // nodes: the loader enforces it so that no learning node can cheat.
  bool ground_truth = false;
  std::string doc;
  // Optional: bytes for the record/replay log. Both or neither.
  std::function<std::string(const void*)> serialize;
  std::function<Expected<std::shared_ptr<const void>>(std::string_view)> deserialize;
  // Optional: a JSON summary (io.WriteJson, debugging).
  std::function<nlohmann::json(const void*)> to_json;

  bool serializable() const { return bool(serialize) && bool(deserialize); }
};

class PayloadTypeRegistry {
 public:
  static PayloadTypeRegistry& instance();

  // Registering the same name twice for the same C++ type is a no-op (a
  // plugin may link a header twice); for a different C++ type it aborts.
  const PayloadType& add(PayloadType type);
  const PayloadType* find(std::string_view name) const;
  const PayloadType* find(std::type_index cpp_type) const;
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<PayloadType>> types_;
};

// The registered descriptor of T; aborts with a message if T was never
// registered (a programming error, not a user error).
const PayloadType& payload_type_of(std::type_index cpp_type);
template <class T>
const PayloadType& payload_type() {
  return payload_type_of(typeid(T));
}

namespace detail {
struct PayloadTypeRegistrar {
  explicit PayloadTypeRegistrar(PayloadType type) { PayloadTypeRegistry::instance().add(std::move(type)); }
};
}  // namespace detail

}  // namespace grounded

#define GROUNDED_CONCAT_INNER_(a, b) a##b
#define GROUNDED_CONCAT_(a, b) GROUNDED_CONCAT_INNER_(a, b)

// GROUNDED_REGISTER_TYPE(CppType, "Name", [](PayloadType& t) { t.doc = ...; ... });
#define GROUNDED_REGISTER_TYPE(CppType, type_name, ...)                                      \
  static const ::grounded::detail::PayloadTypeRegistrar GROUNDED_CONCAT_(grounded_type_reg_, \
                                                                         __COUNTER__){       \
      [] {                                                                                  \
        ::grounded::PayloadType t;                                                          \
        t.name = type_name;                                                                 \
        t.cpp_type = typeid(CppType);                                                       \
        __VA_OPT__((__VA_ARGS__)(t);)                                                       \
        return t;                                                                           \
      }()}
