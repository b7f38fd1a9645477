// Registers the plain data types of nodes/data with the engine: their stable
// names, JSON views and (with the record log) their byte forms.
#include "engine/payload_type.h"
#include "nodes/data/serialize.h"
#include "nodes/data/table.h"

namespace grounded::data {
namespace {

nlohmann::json table_json(const void* p) {
  const auto& t = *static_cast<const Table*>(p);
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < t.values.cols(); ++c) row.push_back(t.values(r, c));
    rows.push_back(std::move(row));
  }
  nlohmann::json out{{"values", rows}};
  if (!t.columns.empty()) out["columns"] = t.columns;
  if (!t.rows.empty()) out["rows"] = t.rows;
  return out;
}

nlohmann::json labels_json(const void* p) {
  const auto& l = *static_cast<const Labels*>(p);
  nlohmann::json out{{"labels", l.labels}};
  if (!l.items.empty()) out["items"] = l.items;
  return out;
}

nlohmann::json label_set_json(const void* p) {
  const auto& l = *static_cast<const LabelSet*>(p);
  nlohmann::json sets = nlohmann::json::object();
  for (size_t i = 0; i < l.names.size(); ++i) sets[l.names[i]] = l.labelings[i];
  return {{"items", l.items}, {"labelings", sets}};
}

nlohmann::json truth_json(const void* p) {
  const auto& t = *static_cast<const TruthLabels*>(p);
  return {{"items", t.items}, {"classes", t.classes}};
}

nlohmann::json text_json(const void* p) { return static_cast<const Text*>(p)->text; }

}  // namespace
}  // namespace grounded::data

GROUNDED_REGISTER_TYPE(grounded::data::Table, "Matrix", [](grounded::PayloadType& t) {
  t.doc = "numeric table: rows are items, columns features, with optional names";
  t.to_json = grounded::data::table_json;
  grounded::data::add_serializer<grounded::data::Table>(t);
});
GROUNDED_REGISTER_TYPE(grounded::data::Labels, "Labels", [](grounded::PayloadType& t) {
  t.doc = "one integer label per item (-1 = missing)";
  t.to_json = grounded::data::labels_json;
  grounded::data::add_serializer<grounded::data::Labels>(t);
});
GROUNDED_REGISTER_TYPE(grounded::data::LabelSet, "LabelSet", [](grounded::PayloadType& t) {
  t.doc = "several named labellings of the same items";
  t.to_json = grounded::data::label_set_json;
  grounded::data::add_serializer<grounded::data::LabelSet>(t);
});
GROUNDED_REGISTER_TYPE(grounded::data::TruthLabels, "TruthLabels", [](grounded::PayloadType& t) {
  t.doc = "human (ground-truth) class of each item; only eval.* nodes may read it";
  t.ground_truth = true;
  t.to_json = grounded::data::truth_json;
  grounded::data::add_serializer<grounded::data::TruthLabels>(t);
});
GROUNDED_REGISTER_TYPE(grounded::data::Text, "Text", [](grounded::PayloadType& t) {
  t.doc = "one short string: a choice that is a name, not a number (e.g. the consensus function that won)";
  t.to_json = grounded::data::text_json;
  grounded::data::add_serializer<grounded::data::Text>(t);
});
