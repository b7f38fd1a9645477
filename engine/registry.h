// The node registry: node type name -> contract + factory. Filled from static
// initialisers (GROUNDED_REGISTER_NODE) of the built-in node library and of
// plugins loaded with --plugin; read-only while graphs run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/contract.h"
#include "engine/node.h"

namespace grounded {

struct NodeType {
  Contract contract;
  std::function<std::unique_ptr<Node>()> create;
};

class NodeRegistry {
 public:
  static NodeRegistry& instance();

  // A second registration of a name aborts: two node types may not share it.
  void add(NodeType type);
  const NodeType* find(std::string_view type) const;
  std::vector<std::string> names() const;  // sorted

 private:
  std::vector<std::unique_ptr<NodeType>> types_;
};

namespace detail {
struct NodeRegistrar {
  explicit NodeRegistrar(NodeType type) { NodeRegistry::instance().add(std::move(type)); }
};
}  // namespace detail

// Loads a shared library of node types (their registrations run on load).
Status load_plugin(const std::string& path);

}  // namespace grounded

#define GROUNDED_REGISTER_NODE(NodeClass)                                                        \
  static const ::grounded::detail::NodeRegistrar GROUNDED_CONCAT_(grounded_node_reg_, __COUNTER__){ \
      ::grounded::NodeType{NodeClass::contract(), [] { return std::make_unique<NodeClass>(); }}}
