// eval.Summary: a graph's headline figures in one place. Name the node `summary` and
// results.json carries them at its top level. Each input stream's name says where its figure
// goes: the parts of the name split at '.' are the path, the last part the field, e.g.
//   combinations.drop_block/audio.scores  -> summary.combinations["drop_block/audio"]
//                                              {information_gain, baseline_mean, baseline_sd, ...}
//   combinations.drop_block/audio.misclassified -> ...["misclassified"]: the item names
//   categories                               -> summary.categories: number of clusters
// What a packet becomes depends on its type and field name:
//   Labels, field "misclassified": the item names; other Labels: the number of clusters (labels >= 0);
//   Text: its string (the consensus function that won, say);
//   TruthLabels of interactions "<object>/<trial>/<behaviour>": counts per behaviour and class;
//   Matrix from eval.InformationGain (field "scores"): information_gain, baseline_mean, baseline_sd,
//   purity, ari; any other one-row Matrix: <field>_<column> for each column (or <field> if it has
//   one unnamed column).
#include <set>

#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::eval {

class SummaryNode : public Node {
 public:
  static Contract contract() {
    return Contract("eval.Summary", "Gathers headline figures into results.json, placed by stream name")
        .input_many("in", "Any",
                    "Labels, Text, TruthLabels or Matrix streams; the stream name is the place (docs/nodes-cluster.md)");
  }

  Status process(Context& ctx) override {
    for (size_t i = 0; i < ctx.input_count("in"); ++i) {
      if (!ctx.has("in", i)) continue;
      Status s = place(ctx, ctx.input_stream("in", i), ctx.packet("in", i));
      if (!s) return s;
    }
    return {};
  }

 private:
  static std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out(1);
    for (char c : s) {
      if (c == '.') out.emplace_back();
      else out.back() += c;
    }
    return out;
  }

  Status place(Context& ctx, const std::string& stream, const Packet& p) {
    const auto parts = split(stream);
    nlohmann::json* at = &ctx.result();
    for (size_t i = 0; i + 1 < parts.size(); ++i) at = &(*at)[parts[i]];
    const std::string& field = parts.back();
    if (p.holds<data::Labels>()) {
      const auto& l = p.get<data::Labels>();
      if (field == "misclassified") {
        (*at)[field] = l.items;
      } else {
        std::set<int> clusters;
        for (int c : l.labels)
          if (c >= 0) clusters.insert(c);
        (*at)[field] = clusters.size();
      }
      return {};
    }
    if (p.holds<data::Text>()) {
      (*at)[field] = p.get<data::Text>().text;
      return {};
    }
    if (p.holds<data::TruthLabels>()) {
      // Ground truth per interaction (hal.Session interaction_truth): counts of each class per
      // behaviour, the item's last part ("<object>/<trial>/<behaviour>").
      const auto& t = p.get<data::TruthLabels>();
      for (size_t i = 0; i < t.items.size() && i < t.classes.size(); ++i) {
        const auto cut = t.items[i].rfind('/');
        auto& n = (*at)[field][cut == std::string::npos ? t.items[i] : t.items[i].substr(cut + 1)][t.classes[i]];
        n = n.is_null() ? 1 : n.get<int64_t>() + 1;
      }
      return {};
    }
    if (!p.holds<data::Table>())
      return node_error(ctx,
                        "stream '" + stream + "': expects Labels, TruthLabels, Text or a Matrix, got " + p.type().name);
    const auto& t = p.get<data::Table>();
    if (t.values.rows() != 1) return node_error(ctx, "stream '" + stream + "': expects a one-row Matrix");
    for (Eigen::Index c = 0; c < t.values.cols(); ++c) {
      const double v = t.values(0, c);
      const std::string col = c < Eigen::Index(t.columns.size()) ? t.columns[size_t(c)] : "";
      if (field == "scores") {
        if (col == "ig") (*at)["information_gain"] = v;
        else if (col == "baseline_mean" || col == "baseline_sd" || col == "purity" || col == "ari") (*at)[col] = v;
      } else if (col.empty() && t.values.cols() == 1) {
        (*at)[field] = v;
      } else {
        (*at)[field + "_" + (col.empty() ? std::to_string(c) : col)] = v;
      }
    }
    return {};
  }
};
GROUNDED_REGISTER_NODE(SummaryNode);

}  // namespace grounded::eval
