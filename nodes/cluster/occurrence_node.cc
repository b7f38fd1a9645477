// cluster.Occurrence: per object, how often each outcome class occurred
// (nodes/cluster/occurrence.h), from the outcome labels of its interactions.
//
// Item-key convention: an interaction is named "<object>/<trial>", as
// data::item_name() names the items of a SequenceSet or SimilarityMatrix (so
// cluster.NormalizedCut's labels of an aligned data set feed this node
// directly). The object is everything before the LAST '/'; a name without '/'
// is an object of its own. Objects are rows in order of first appearance.
#include <map>

#include "engine/registry.h"
#include "nodes/cluster/occurrence.h"
#include "nodes/data/cluster_node_util.h"
#include "nodes/data/signals_node_util.h"

namespace grounded::cluster {

class OccurrenceNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.Occurrence",
                    "Per object, the distribution (or counts) of the outcome classes of its interactions")
        .input("outcomes", "Any",
               "outcome class per interaction, items named <object>/<trial>: Labels, or a one-column Matrix "
               "(io.ReadCsv of item,label); a negative label = no class, not counted")
        .output("occurrence", "Matrix", "rows are objects (first appearance order), columns class0..class<K-1>")
        .param_enum("norm", {"probability", "counts"}, "probability",
                    "probability: each row divided by the object's counted interactions (ch. 5); counts: raw")
        .param_int("classes", -1, "number of outcome classes K; -1 = largest label + 1", -1, 1000000);
  }

  Status process(Context& ctx) override {
    return data::guarded(ctx, "", [&]() -> Status {  // labels_of names the port itself
      const data::Labels outcomes = data::labels_of(ctx.packet("outcomes"), "outcomes");
      if (outcomes.items.empty() && !outcomes.labels.empty())
        return node_error(ctx, "outcomes: the items are unnamed; name them <object>/<trial> to group by object");
      data::Table out;
      std::map<std::string, int> index;
      std::vector<int> object_of;
      for (const auto& item : outcomes.items) {
        const auto cut = item.rfind('/');
        const std::string object = cut == std::string::npos ? item : item.substr(0, cut);
        const auto [it, added] = index.emplace(object, int(out.rows.size()));
        if (added) out.rows.push_back(object);
        object_of.push_back(it->second);
      }
      const int classes = ctx.param<int>("classes");
      for (size_t i = 0; i < outcomes.labels.size(); ++i)
        if (classes >= 0 && outcomes.labels[i] >= classes)
          return node_error(ctx, "outcomes: item '" + outcomes.items[i] + "' has class " +
                                     std::to_string(outcomes.labels[i]) + ", but classes is " +
                                     std::to_string(classes));
      const OccurrenceNorm norm =
          ctx.param<std::string>("norm") == "counts" ? OccurrenceNorm::counts : OccurrenceNorm::probability;
      out.values = occurrence(object_of, outcomes.labels, int(out.rows.size()), classes, norm);
      for (Eigen::Index c = 0; c < out.values.cols(); ++c) out.columns.push_back("class" + std::to_string(c));
      ctx.result() = {{"objects", out.rows.size()}, {"classes", out.values.cols()},
                      {"interactions", outcomes.labels.size()}};
      ctx.emit("occurrence", std::move(out));
      return {};
    });
  }
};
GROUNDED_REGISTER_NODE(OccurrenceNode);

}  // namespace grounded::cluster
