// Registers the clustering payload types (data/cluster_types.h) with the
// engine: stable names, JSON views and byte forms for the record log.
#include <cfloat>

#include "engine/bytes.h"
#include "engine/payload_type.h"
#include "nodes/data/cluster_types.h"
#include "nodes/data/serialize.h"

namespace grounded::data {

inline void encode(ByteWriter& w, const NcutTree& t) {
  w.write_strings(t.items);
  w.write_u64(t.nodes.size());
  for (const auto& n : t.nodes) {
    encode_ints(w, n.items);
    w.write_i32(n.parent);
    w.write_i32(n.left);
    w.write_i32(n.right);
    w.write_i32(n.label);
    w.write_bool(n.tried);
    w.write_f64(n.ncut);
    w.write_f64(n.lambda);
  }
}

inline Status decode(ByteReader& r, NcutTree& t) {
  auto items = r.read_strings();
  if (!items) return items.error();
  t.items = std::move(*items);
  auto count = r.read_u64();
  if (!count) return count.error();
  // Each node takes at least 8 + 4 * 4 + 1 + 16 bytes: refuse impossible counts.
  if (*count > r.remaining() / 41) return r.error_here("NcutTree node count larger than the payload");
  t.nodes.assign(size_t(*count), {});
  for (auto& n : t.nodes) {
    GROUNDED_RETURN_IF_ERROR(decode_ints(r, n.items));
    for (int* field : {&n.parent, &n.left, &n.right, &n.label}) {
      auto v = r.read_i32();
      if (!v) return v.error();
      *field = *v;
    }
    auto tried = r.read_bool();
    if (!tried) return tried.error();
    n.tried = *tried;
    for (double* field : {&n.ncut, &n.lambda}) {
      auto v = r.read_f64();
      if (!v) return v.error();
      *field = *v;
    }
  }
  return {};
}

namespace {

nlohmann::json ncut_tree_json(const void* p) {
  const auto& t = *static_cast<const NcutTree*>(p);
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : t.nodes) {
    nlohmann::json j{{"size", n.items.size()}, {"parent", n.parent}, {"tried", n.tried}};
    if (n.left >= 0) j["children"] = {n.left, n.right};
    if (n.label >= 0) {
      j["label"] = n.label;
      std::vector<std::string> names;
      for (int i : n.items) names.push_back(t.items.empty() ? std::to_string(i) : t.items[size_t(i)]);
      j["items"] = names;
    }
    if (n.tried) {
      // JSON has no infinity: a split with no threshold is written as null.
      j["ncut"] = n.ncut == DBL_MAX ? nlohmann::json(nullptr) : nlohmann::json(n.ncut);
      j["lambda"] = n.lambda;
    }
    nodes.push_back(std::move(j));
  }
  return {{"items", t.items.size()}, {"nodes", nodes}};
}

}  // namespace
}  // namespace grounded::data

GROUNDED_REGISTER_TYPE(grounded::data::NcutTree, "NcutTree", [](grounded::PayloadType& t) {
  t.doc = "recursion tree of cluster.NormalizedCut: parts, their Ncut values, leaves = clusters";
  t.to_json = grounded::data::ncut_tree_json;
  grounded::data::add_serializer<grounded::data::NcutTree>(t);
});
