// eval.NovelAccuracy: how many novel objects a visual model put in the right category. The
// model predicts a learned category id per novel object (e.g. learn.Knn over the training
// objects' interaction categories); each category is named by the majority human class of the
// training objects in it (truth seen here, in an evaluation node, and nowhere upstream), and a
// novel object is correct when its predicted category's name is its own class (thesis §4.5, §5.5).
#include <map>

#include "engine/registry.h"
#include "nodes/data/cluster_node_util.h"
#include "nodes/data/signals_node_util.h"

namespace grounded::eval {

class NovelAccuracyNode : public Node {
 public:
  static Contract contract() {
    return Contract("eval.NovelAccuracy",
                    "Correct novel-object categorisations: predicted category, named by the training objects' "
                    "majority class, against each novel object's class")
        .input("predicted", "Any", "predicted category per novel object: Labels, or a one-column Matrix")
        .input("truth", "TruthLabels", "class of each novel object")
        .input("categories", "Labels", "the learned category of each training object")
        .input("train_truth", "TruthLabels", "class of each training object")
        .output("scores", "Matrix", "one row: correct, total")
        .output("misclassified", "Labels", "novel objects whose predicted category names another class");
  }

  Status process(Context& ctx) override {
    for (const char* port : {"predicted", "truth", "categories", "train_truth"})
      if (ctx.has(port)) latest_[port] = ctx.packet(port);
    return {};
  }

  Status close(Context& ctx) override {
    for (const char* port : {"predicted", "truth", "categories", "train_truth"})
      if (!latest_.count(port)) return node_error(ctx, std::string("input '") + port + "' never carried a packet");
    return data::guarded(ctx, "", [&]() -> Status {
      const data::MatchedTruth train =
          data::match_truth(latest_["categories"].get<data::Labels>(), latest_["train_truth"].get<data::TruthLabels>());
      // Majority class per category; a tie goes to the class first in name order.
      std::map<int, std::map<int, int>> votes;
      for (size_t i = 0; i < train.items.size(); ++i)
        if (train.clusters[i] >= 0) ++votes[train.clusters[i]][train.truth[i]];
      std::map<int, std::string> name;
      for (const auto& [cluster, v] : votes) {
        int best = -1, count = -1;
        for (const auto& [cls, n] : v)
          if (n > count) best = cls, count = n;
        name[cluster] = train.classes[size_t(best)];
      }
      const data::MatchedTruth novel = data::match_truth(data::labels_of(latest_["predicted"], "predicted"),
                                                         latest_["truth"].get<data::TruthLabels>());
      int correct = 0, total = 0;
      data::Labels wrong;
      nlohmann::json wrong_json = nlohmann::json::array();
      for (size_t i = 0; i < novel.items.size(); ++i) {
        ++total;
        const auto it = name.find(novel.clusters[i]);
        const std::string predicted = it == name.end() ? "" : it->second;
        if (predicted == novel.classes[size_t(novel.truth[i])]) {
          ++correct;
        } else {
          // A view "<object>/<trial>" is reported as its object.
          wrong.items.push_back(data::object_of(novel.items[i]));
          wrong.labels.push_back(novel.clusters[i]);
          wrong_json.push_back({{"item", data::object_of(novel.items[i])}, {"predicted", predicted},
                                {"truth", novel.classes[size_t(novel.truth[i])]}});
        }
      }
      data::Table scores;
      scores.columns = {"correct", "total"};
      scores.values.resize(1, 2);
      scores.values << correct, total;
      ctx.emit("scores", std::move(scores));
      ctx.emit("misclassified", std::move(wrong));
      ctx.result() = {{"correct", correct}, {"total", total}, {"misclassified", wrong_json}};
      return {};
    });
  }

 private:
  std::map<std::string, Packet> latest_;
};
GROUNDED_REGISTER_NODE(NovelAccuracyNode);

}  // namespace grounded::eval
